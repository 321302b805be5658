"""The Warp global-alignment stage: sample → optimise → post-filter (paper §IV-B).

``WarpAligner(config).run(request) -> StageResult`` is the stage;
``WarpAligner(config, device=...).align_arrays(inputs) -> AlignmentResult`` the plain-array engine
under it. Only warp and numpy are needed at run time, so the same code runs on ``device="cpu"``
(CI) and ``device="cuda"``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from dexonomy_plugins.align_warp.arrays import AlignmentInputs, AlignmentResult, Candidates
from dexonomy_plugins.align_warp.config import AlignConfig
from dexonomy_plugins.align_warp.filters import ALIGN_FILTERS, FILTERS, FilterInput, filter_reasons
from dexonomy_plugins.align_warp.sampling import sample_initial_poses

from dexonomy_core.errors import StageError
from dexonomy_core.so3 import quat_normalize, quat_to_matrix, wxyz_to_xyzw, xyzw_to_wxyz

if TYPE_CHECKING:
    import warp as wp


class QualityFn(Protocol):
    """Batched grasp-quality QP: the residual e per grasp (lower is better).

    Args:
        points: (K, M, 3) float64, metres, object frame (origin = object centre, the torque arm).
        normals: (K, M, 3) float64, unit inward object normals.
        n_contacts: (K,) int, valid rows of ``points`` / ``normals``.
        mu: (tangential, torsional) friction coefficients.
        scale: (K,) float64, metres: each grasp's object scale (half diagonal).

    Returns:
        (K,) float64 residuals e (paper eq. 5, g = 0); inf or NaN for an infeasible grasp.
    """

    def __call__(
        self,
        points: np.ndarray,
        normals: np.ndarray,
        n_contacts: np.ndarray,
        mu: tuple[float, float],
        scale: np.ndarray,
    ) -> np.ndarray: ...


def _sync(device: str) -> None:
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    wp.synchronize_device(device)


class WarpScene:
    """Device-side arrays for one batch of samples (meshes, padded template arrays, indices).

    Args:
        inputs: templates and objects.
        template_index, object_index: (N,) int per sample.
        device: Warp device, ``"cpu"`` or ``"cuda[:i]"``.
    """

    def __init__(
        self, inputs: AlignmentInputs, template_index: np.ndarray, object_index: np.ndarray, device: str
    ) -> None:
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()

        self.device = device
        self.n = len(template_index)
        tpls = inputs.templates
        self.m = max(t.n_contacts for t in tpls)
        self.s_max = max(1, max(len(t.segments) for t in tpls))
        n_t = len(tpls)
        hp = np.zeros((n_t, self.m, 3))
        hn = np.zeros((n_t, self.m, 3))
        cw = np.zeros((n_t, self.m))
        sa = np.zeros((n_t, self.s_max, 3))
        sb = np.zeros((n_t, self.s_max, 3))
        ns = np.zeros(n_t, dtype=np.int32)
        for k, t in enumerate(tpls):
            hp[k, : t.n_contacts] = t.points
            hn[k, : t.n_contacts] = t.normals
            cw[k, : t.n_contacts] = t.weights
            sa[k, : len(t.segments)] = t.segments[:, 0]
            sb[k, : len(t.segments)] = t.segments[:, 1]
            ns[k] = len(t.segments)
        self.hand_p_np, self.hand_n_np, self.contact_w_np = hp, hn, cw
        self.n_contacts_np = np.array([t.n_contacts for t in tpls])
        f32 = np.float32
        self.hand_p: Any = wp.array(hp.astype(f32), dtype=wp.vec3, device=device)
        self.hand_n: Any = wp.array(hn.astype(f32), dtype=wp.vec3, device=device)
        self.contact_w: Any = wp.array(cw.astype(f32), dtype=float, device=device)
        self.seg_a: Any = wp.array(sa.astype(f32), dtype=wp.vec3, device=device)
        self.seg_b: Any = wp.array(sb.astype(f32), dtype=wp.vec3, device=device)
        self.n_segments: Any = wp.array(ns, dtype=int, device=device)
        self.meshes = [
            wp.Mesh(
                points=wp.array(o.vertices.astype(f32), dtype=wp.vec3, device=device),
                indices=wp.array(o.faces.astype(np.int32).reshape(-1), dtype=int, device=device),
                support_winding_number=True,
            )
            for o in inputs.objects
        ]
        self.mesh_ids: Any = wp.array(
            np.array([m.id for m in self.meshes], dtype=np.uint64), dtype=wp.uint64, device=device
        )
        self.tpl_idx_np = np.asarray(template_index, dtype=np.int32)
        self.obj_idx_np = np.asarray(object_index, dtype=np.int32)
        self.tpl_idx: Any = wp.array(self.tpl_idx_np, dtype=int, device=device)
        self.obj_idx: Any = wp.array(self.obj_idx_np, dtype=int, device=device)
        self.y = wp.zeros((self.n, self.m), dtype=wp.vec3, device=device)
        self.nf = wp.zeros((self.n, self.m), dtype=wp.vec3, device=device)
        self.energy = wp.zeros(self.n, dtype=float, device=device, requires_grad=True)

    def params_array(self, params: np.ndarray) -> wp.array:
        """(N, 8) numpy -> device array with gradient storage."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()

        return wp.array(params.astype(np.float32), dtype=float, device=self.device, requires_grad=True)

    def closest(self, params: wp.array) -> None:
        """Fill ``self.y`` / ``self.nf`` with the nearest points / outward face normals."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()
        from dexonomy_plugins.align_warp import kernels

        wp.launch(
            kernels.closest_points_kernel,
            dim=(self.n, self.m),
            inputs=[params, self.tpl_idx, self.obj_idx, self.mesh_ids, self.hand_p, self.contact_w],
            outputs=[self.y, self.nf],
            device=self.device,
        )

    def _launch_energy(self, params: wp.array, k_p: float, k_n: float) -> None:
        """Add the energy of the current nearest points into ``self.energy`` (one launch)."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()
        from dexonomy_plugins.align_warp import kernels

        wp.launch(
            kernels.energy_kernel,
            dim=self.n,
            inputs=[
                params,
                self.tpl_idx,
                self.hand_p,
                self.hand_n,
                self.contact_w,
                self.y,
                self.nf,
                self.m,
                k_p,
                k_n,
            ],
            outputs=[self.energy],
            device=self.device,
        )

    def energy_forward(self, params: wp.array, k_p: float, k_n: float) -> None:
        """Zero and compute ``self.energy`` from the current nearest points (no tape)."""
        self.energy.zero_()
        self._launch_energy(params, k_p, k_n)

    def record_energy(self, params: wp.array, k_p: float, k_n: float) -> wp.Tape:
        """Zero and compute ``self.energy`` from the current nearest points, on a new tape."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()

        self.energy.zero_()
        tape = wp.Tape()
        with tape:
            self._launch_energy(params, k_p, k_n)
        return tape


def pack_params(quat_wxyz: np.ndarray, pos: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """(N,4) w,x,y,z + (N,3) metres + (N,) metres -> (N, 8) kernel parameters."""
    return np.concatenate([wxyz_to_xyzw(quat_wxyz), pos, np.log(scale)[:, None]], axis=1)


def unpack_params(params: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, 8) kernel parameters -> unit w,x,y,z (N,4), position (N,3) metres, scale (N,) metres."""
    p = np.asarray(params, dtype=np.float64)
    return quat_normalize(xyzw_to_wxyz(p[:, :4])), p[:, 4:7], np.exp(p[:, 7])


def energy_and_gradient(
    scene: WarpScene, params: np.ndarray, k_p: float, k_n: float
) -> tuple[np.ndarray, np.ndarray]:
    """Energy (N,) and its gradient (N, 8) w.r.t. the packed parameters (for tests and tools)."""
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    p = scene.params_array(params)
    scene.closest(p)
    tape = scene.record_energy(p, k_p, k_n)
    tape.backward(grads={scene.energy: wp.ones(scene.n, dtype=float, device=scene.device)})
    return scene.energy.numpy().astype(np.float64), p.grad.numpy().astype(np.float64)


def optimise(
    scene: WarpScene, params0: np.ndarray, cfg: AlignConfig, scale_bounds: tuple[float, float]
) -> np.ndarray:
    """Adam on all samples at once; returns the (N, 8) parameters (device arrays left with the
    nearest points of that pose in ``scene.y`` / ``scene.nf``): the final iterate, or with
    ``cfg.keep_best`` each sample's lowest-energy iterate (the start included)."""
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()
    from dexonomy_plugins.align_warp import kernels

    dev = scene.device
    params = scene.params_array(params0)
    m1 = wp.zeros((scene.n, 8), dtype=float, device=dev)
    m2 = wp.zeros((scene.n, 8), dtype=float, device=dev)
    lr_scale = cfg.lr_scale if cfg.optimize_scale else 0.0
    lr: Any = wp.array(
        np.array([cfg.lr_rot] * 4 + [cfg.lr_trans] * 3 + [lr_scale], dtype=np.float32), device=dev
    )
    ones = wp.ones(scene.n, dtype=float, device=dev)
    log_lo, log_hi = float(np.log(scale_bounds[0])), float(np.log(scale_bounds[1]))
    tape = None
    best_energy = wp.full(scene.n, float("inf"), dtype=float, device=dev) if cfg.keep_best else None
    best_params = wp.clone(params) if cfg.keep_best else None

    def keep_best() -> None:
        wp.launch(
            kernels.keep_best_kernel,
            dim=scene.n,
            inputs=[scene.energy, params, best_energy, best_params],
            device=dev,
        )

    for k in range(cfg.steps):
        scene.closest(params)
        if tape is None:  # the energy launch only reads its inputs: record once, replay its adjoint
            tape = scene.record_energy(params, cfg.k_p, cfg.k_n)
        elif cfg.keep_best:
            scene.energy_forward(params, cfg.k_p, cfg.k_n)
        if cfg.keep_best:
            keep_best()
        tape.backward(grads={scene.energy: ones})
        frac = k / max(cfg.steps - 1, 1)
        wp.launch(
            kernels.adam_kernel,
            dim=(scene.n, 8),
            inputs=[
                params,
                params.grad,
                m1,
                m2,
                lr,
                float(cfg.lr_final_ratio**frac),
                cfg.adam_beta1,
                cfg.adam_beta2,
                float(1.0 / (1.0 - cfg.adam_beta1 ** (k + 1))),
                float(1.0 / (1.0 - cfg.adam_beta2 ** (k + 1))),
                cfg.adam_eps,
                log_lo,
                log_hi,
            ],
            device=dev,
        )
        tape.zero()
    scene.closest(params)
    if best_params is not None:
        scene.energy_forward(params, cfg.k_p, cfg.k_n)
        keep_best()
        params = best_params
        scene.closest(params)
    return params.numpy().astype(np.float64)


class PoseEvaluation:
    """Contact errors of the final poses (numpy, float64).

    Attributes:
        quat (N,4) w,x,y,z; pos (N,3) m; scale (N,) m; dist (N,M) m; cos (N,M);
        points_obj (N,M,3) m object frame; normals_obj (N,M,3) inward; energy (N,) (sum over
        contacts); valid (N,M) bool.
    """

    def __init__(self, scene: WarpScene, params: np.ndarray, cfg: AlignConfig) -> None:
        self.quat, self.pos, self.scale = unpack_params(params)
        y = scene.y.numpy().astype(np.float64)
        nf = scene.nf.numpy().astype(np.float64)
        tpl = scene.tpl_idx_np
        self.valid = scene.contact_w_np[tpl] > 0
        rot = quat_to_matrix(self.quat)
        p_o = self.pos[:, None, :] + self.scale[:, None, None] * np.einsum("nij,nmj->nmi", rot, y)
        n_o = -np.einsum("nij,nmj->nmi", rot, nf)
        dp = scene.hand_p_np[tpl] - p_o
        dn = scene.hand_n_np[tpl] - n_o
        self.dist = np.where(self.valid, np.linalg.norm(dp, axis=2), 0.0)
        self.cos = np.where(self.valid, np.sum(scene.hand_n_np[tpl] * n_o, axis=2), 1.0)
        # how far each hand contact lies inside the object (along the inward normal), >= 0
        self.depth = np.where(self.valid, np.maximum(np.sum(dp * n_o, axis=2), 0.0), 0.0)
        self.energy = np.sum(
            scene.contact_w_np[tpl] * (cfg.k_p * np.sum(dp * dp, axis=2) + cfg.k_n * np.sum(dn * dn, axis=2)),
            axis=1,
        )
        self.points_obj = np.where(self.valid[..., None], self.scale[:, None, None] * y, 0.0)
        self.normals_obj = np.where(self.valid[..., None], -nf, 0.0)

    @property
    def max_dist(self) -> np.ndarray:
        return self.dist.max(axis=1)

    @property
    def max_angle_deg(self) -> np.ndarray:
        return np.degrees(np.arccos(np.clip(self.cos.min(axis=1), -1.0, 1.0)))


def _check_device(device: str) -> None:
    """Refuse a CUDA device this machine lacks before any work (Warp itself would print native
    errors first)."""
    from dexonomy_core.warp_support import missing_cuda_device

    have = missing_cuda_device(device)
    if have is not None:
        raise StageError(
            f"Warp device {device!r} is not available: this machine has {have}",
            "use --device cpu, or cuda / cuda:N on a machine with an NVIDIA GPU",
        )


class WarpAligner:
    """Stage ``align:warp``: global alignment on Warp (the :class:`~dexonomy_core.stages.Aligner`
    protocol).

    :meth:`run` takes an :class:`~dexonomy_core.records.AlignmentRequest` and returns a
    :class:`~dexonomy_core.stages.StageResult` over the full AlignmentBatch;
    :meth:`align_arrays` is the plain-array engine under it (warp + numpy only).

    Args:
        config: an :class:`AlignConfig` or a mapping of its fields.
        device: Warp device (``"cpu"``, ``"cuda"``, ``"cuda:1"``); overrides ``config.device``.
        quality_fn: batched grasp-quality QP (:class:`QualityFn`); None uses
            :class:`~dexonomy_plugins.align_warp.quality.CoreQuality` (the core's batched QP) when
            ``config.quality`` is on; with it off the filter is skipped (reported in
            ``AlignmentResult.skipped_filters``).
    """

    kind = "align"
    name = "warp"

    def __init__(
        self,
        config: AlignConfig | Mapping[str, Any] | None = None,
        *,
        device: str | None = None,
        quality_fn: QualityFn | Callable[..., np.ndarray] | None = None,
    ) -> None:
        self.config = config if isinstance(config, AlignConfig) else AlignConfig.from_mapping(config)
        if device is not None:
            self.config = self.config.model_copy(update={"device": device})
        self.context: Any = None
        self._quality_fn = quality_fn
        self.quality_fn: Any = None
        self.device = "cpu"
        self._set_device(self.config.device or "cpu")

    def _set_device(self, device: str) -> None:
        _check_device(device)
        self.device = device
        self.quality_fn = self._quality_fn
        if self.quality_fn is None and self.config.quality:
            from dexonomy_plugins.align_warp.quality import CoreQuality

            self.quality_fn = CoreQuality(
                self.config.quality_backend, device, torque_length=self.config.quality_torque_length
            )

    def open(self, context: Any) -> None:
        """Take the run's hand and (unless the config names one) its device."""
        self.context = context
        if self.config.device is None and context.device != self.device:
            self._set_device(context.device)

    def close(self) -> None:
        """Nothing is held between requests (Warp keeps its kernel cache)."""

    def warmup(self, device: str | None = None) -> None:
        """Compile (or load from the kernel cache) the stage's Warp kernels for ``device``."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()
        from dexonomy_plugins.align_warp import kernels

        wp.load_module(kernels, device=device or self.device)
        from dexonomy_plugins.align_warp.quality import CoreQuality

        if isinstance(self.quality_fn, CoreQuality) and self.quality_fn.backend == "warp":
            from dexonomy_core.quality import wolfe_warp

            wp.load_module(wolfe_warp, device=device or self.device)

    def _scale_bounds(self, scales: list[float]) -> tuple[float, float]:
        if self.config.scale_bounds is not None:
            return self.config.scale_bounds
        lo, hi = min(scales), max(scales)
        return (lo * 0.8, hi * 1.25) if lo == hi else (lo, hi)

    def run(self, batch: Any) -> Any:
        """An :class:`~dexonomy_core.records.AlignmentRequest` in; a
        :class:`~dexonomy_core.stages.StageResult` out whose ``output`` holds the kept rows of
        the :class:`~dexonomy_core.records.AlignmentBatch` and ``detail`` every row with the
        filter that removed it. Draws use ``request.seed + config.seed``."""
        from dexonomy_plugins.align_warp.request import batch_from_result, inputs_from_request

        from dexonomy_core.stages import StageResult

        request = batch
        hand = getattr(self.context, "hand", None)
        if hand is None or hand.name != request.hand:
            from dexonomy_core.hand import load_hand

            hand = load_hand(request.hand)
        seed = (int(request.seed) + int(self.config.seed)) % 2**32
        result = self.align_arrays(inputs_from_request(request, hand, seed, self.config.palm_contact_weight))
        full = batch_from_result(request, result)
        return StageResult.from_alignment(self.kind, self.name, full, timings=result.timings)

    def align_arrays(self, inputs: AlignmentInputs) -> AlignmentResult:
        """Sample, optimise and filter plain arrays; see :class:`AlignmentResult`."""
        from dexonomy_core.warp_support import import_warp

        wp = import_warp()

        cfg = self.config
        try:
            dev = str(wp.get_device(self.device))
        except Exception as exc:  # warp raises a bare RuntimeError / ValueError
            raise StageError(
                f"Warp device {self.device!r} is not available ({exc})",
                "use --device cpu, or cuda / cuda:N on a machine with an NVIDIA GPU",
            ) from None
        timings: dict[str, float] = {}
        t0 = time.perf_counter()
        self.warmup(dev)
        timings["kernel_load"] = time.perf_counter() - t0  # compile or cache load; not in "total"
        t_start = time.perf_counter()

        samples = sample_initial_poses(inputs)
        scene = WarpScene(inputs, samples.template_index, samples.object_index, dev)
        _sync(dev)
        timings["sampling"] = time.perf_counter() - t_start

        t0 = time.perf_counter()
        params = optimise(
            scene,
            pack_params(samples.obj_quat, samples.obj_pos, samples.scale),
            cfg,
            self._scale_bounds(list(inputs.scales)),
        )
        ev = PoseEvaluation(scene, params, cfg)
        _sync(dev)
        timings["optimisation"] = time.perf_counter() - t0

        alive = np.arange(len(samples))
        removed: dict[str, int] = {}
        removed_at = np.full(len(samples), -1, dtype=np.int8)
        x = FilterInput(
            cfg,
            inputs,
            samples,
            scene,
            params,
            ev,
            quality_fn=self.quality_fn,
            quality=np.full(len(samples), np.nan),
        )
        for k, f in enumerate(ALIGN_FILTERS):
            t0 = time.perf_counter()
            kept = f.select(x, alive)
            removed[f.name] = int(len(alive) - len(kept))
            removed_at[np.setdiff1d(alive, kept)] = k
            alive = kept
            timings[f.name] = time.perf_counter() - t0
        skipped, quality = x.skipped, x.quality
        timings["total"] = time.perf_counter() - t_start

        cands = Candidates(
            sample_index=alive.astype(np.int64),
            template_index=samples.template_index[alive].astype(np.int64),
            object_index=samples.object_index[alive].astype(np.int64),
            scale=ev.scale[alive],
            obj_quat=ev.quat[alive],
            obj_pos=ev.pos[alive],
            energy=ev.energy[alive],
            max_contact_dist=ev.max_dist[alive],
            max_contact_angle_deg=ev.max_angle_deg[alive],
            contact_points_obj=ev.points_obj[alive],
            contact_normals_obj=ev.normals_obj[alive],
            n_contacts=scene.n_contacts_np[samples.template_index[alive]].astype(np.int64),
            quality=quality[alive],
        )
        return AlignmentResult(
            candidates=cands,
            samples=len(samples),
            removed_by={name: removed[name] for name in FILTERS},
            skipped_filters=skipped,
            timings=timings,
            device=dev,
            seed=inputs.seed,
            config=cfg.to_dict(),
            template_names=[t.name for t in inputs.templates],
            object_names=[o.name for o in inputs.objects],
            removed_at=removed_at,
            sample_object_index=samples.object_index.astype(np.int64),
            sample_template_index=samples.template_index.astype(np.int64),
        )


def filter_reports(result: AlignmentResult) -> list[Any]:
    """The result's per-filter counts as :class:`dexonomy_core.stages.FilterReport` rows, in order."""
    from dexonomy_core.stages import FilterReport

    reasons = filter_reasons(AlignConfig.from_mapping(result.config))
    rows, n_in = [], result.samples
    for name in FILTERS:
        rows.append(FilterReport(name=name, reason=reasons[name], n_in=n_in, removed=result.removed_by[name]))
        n_in -= result.removed_by[name]
    return rows


def make_stage(config: Mapping[str, Any] | None = None) -> WarpAligner:
    """Stage factory registered as ``align:warp``: ``config`` holds :class:`AlignConfig` fields
    plus, from Python, an optional ``quality_fn`` (a :class:`QualityFn`)."""
    values = dict(config or {})
    quality_fn = values.pop("quality_fn", None)
    return WarpAligner(values, quality_fn=quality_fn)
