"""The plugin contract: every hook a dexonomy plugin may implement.

A plugin is a module (or object) registered under the entry-point group ``dexonomy`` in its
distribution's metadata, exactly as the built-in plugins in ``plugins/`` are::

    [project.entry-points.dexonomy]
    my_hand = "my_package.dexonomy_plugin"

and implements any of the hooks below, each decorated with ``@hookimpl`` (``from
dexonomy_core.hookspecs import hookimpl``) and taking the arguments named in its spec. Loading
refuses, in one line naming the plugin, a decorated function whose name matches no hook (with
the closest hook name), a function named like a hook but not decorated (pluggy would ignore it),
and a hook whose argument names differ from its spec — so a plugin never silently does nothing.

Every ``dexonomy_register_*`` hook but ``dexonomy_register_commands`` (which gets the Typer app)
is called once per process with a registry to fill; results are not collected (the registry is
the result). Registered names are normalised (``"My-Hand"`` -> ``my_hand``). Heavy imports (mujoco, warp, pinocchio, coal)
belong inside the objects a plugin registers, never at module import time: plugins are loaded
for every command, including ``dexonomy --help``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import pluggy

if TYPE_CHECKING:  # heavy or circular types only for the type checker
    import typer

    from dexonomy_core.registries import (
        CheckResult,
        ExecutorRegistry,
        ExporterRegistry,
        GraspReaderRegistry,
        HandRegistry,
        SinkRegistry,
        StageRegistry,
        TaxonomyRegistry,
    )

PROJECT_NAME = "dexonomy"

hookspec = pluggy.HookspecMarker(PROJECT_NAME)
hookimpl = pluggy.HookimplMarker(PROJECT_NAME)


@hookspec
def dexonomy_register_hands(registry: HandRegistry) -> None:
    """Add hand descriptions.

    Args:
        registry: call ``registry.add(name, path_to_hand_yaml)`` once per hand, with an
            absolute path (``Path(__file__).parent / "my_hand" / "hand.yaml"``) to a file whose
            ``name:`` is ``name`` (both are checked). The YAML is validated lazily, when the hand
            is used, so a broken description in one plugin never stops the others from loading.
            Its fields are documented in :mod:`dexonomy_core.hand.schema`; a new hand also needs
            templates (``dexonomy_register_taxonomy``'s ``add_template_dir``, authored with
            ``dexonomy templates new``) before ``synth`` can use it.

    Call semantics: every implementation is called once; duplicate hand names are an error
    that names both plugins. Since 0.1.
    """


@hookspec
def dexonomy_register_taxonomy(registry: TaxonomyRegistry) -> None:
    """Add grasp-type definition files and template folders.

    Args:
        registry: ``registry.add_types_file(path)`` adds a YAML of grasp types (schema of
            ``taxonomy/grasp_types.yaml``); ``registry.add_template_dir(path)`` adds a folder
            laid out as ``<hand>/<slug>[_<variant>].yaml``.

    Call semantics: every implementation is called once; a grasp-type number or slug defined
    twice is an error. Since 0.1.
    """


@hookspec
def dexonomy_register_stages(registry: StageRegistry) -> None:
    """Add implementations of pipeline stages.

    Args:
        registry: ``registry.add(kind, name, factory)`` where ``kind`` is one of
            ``registry.kinds`` (``align``, ``refine``, ``validate``, ``evolve``) and
            ``factory(config: Mapping[str, Any]) -> Stage`` builds a configured stage: the
            protocol of its kind (:class:`dexonomy_core.stages.Aligner`, ``Refiner``,
            ``Validator``, ``Evolver``): ``open(context)`` once with the run's
            :class:`~dexonomy_core.stages.RunContext`, ``run(batch)`` per batch, ``close()``
            once. A :class:`dexonomy_core.stages.BaseStage` subclass is itself such a factory.
            Import heavy libraries inside the factory; ``dexonomy stages check KIND:NAME``
            runs the conformance suite on it. ``default_for=("cpu", "cuda")`` makes it the
            stage of its kind a run on those devices uses when it names none (one per kind
            and device family; on ``cuda`` the ``cpu`` default serves where none is registered).

    Call semantics: every implementation is called once; ``(kind, name)`` pairs are unique.
    Since 0.1.
    """


@hookspec
def dexonomy_register_sinks(registry: SinkRegistry) -> None:
    """Add record sinks (loggers, dataset writers, exporters).

    Args:
        registry: ``registry.add(name, factory)`` where ``factory(run)`` builds a sink for
            one run (``run`` a :class:`dexonomy_core.logging.RunInfo`: id, folder, seed,
            config). A sink has a ``name`` attribute and the methods of
            :class:`dexonomy_core.logging.Sink`: ``open(run)`` once, ``write_stage(log)`` after
            every stage (``log`` a :class:`dexonomy_core.logging.StageLog`; ``log.to_dict()``
            is plain JSON), ``close()`` once — also when the run fails. ``--log NAME`` selects
            it; an exception it raises stops the run as one error naming the sink.

    Call semantics: every implementation is called once; names are unique. Since 0.1.
    """


@hookspec
def dexonomy_register_grasp_readers(registry: GraspReaderRegistry) -> None:
    """Add readers of grasp files made by other tools, so that ``dexonomy validate`` (and
    :func:`dexonomy_core.validation.validate`) can judge them.

    Args:
        registry: ``registry.add(name, reader)`` where ``reader`` has the methods of
            :class:`dexonomy_core.validation.GraspReader`: ``claims(paths) -> bool`` (cheap: do
            these files look like this format?) and ``read(paths, hand) -> list[ReadGrasp]``
            (one entry per grasp file; an unreadable file is an entry with ``error`` set, never
            an exception) and the attribute ``force_frame`` (``"world"`` or ``"object"``: the
            frame whose axes the six test forces follow for this format).

    Call semantics: every implementation is called once; names are unique. Since 0.1.
    """


@hookspec
def dexonomy_register_exporters(registry: ExporterRegistry) -> None:
    """Add writers of other tools' grasp formats, so that ``dexonomy export FORMAT RUN --out DIR``
    (and :func:`dexonomy_core.export.export`) can write them.

    Args:
        registry: ``registry.add(name, exporter)`` where ``exporter`` is a callable with the
            signature of :class:`dexonomy_core.export.Exporter`: ``exporter(run, out_dir, *,
            objects_dir, successes_only, overwrite, hand)`` returning an
            :class:`dexonomy_core.export.ExportReport`.

    Call semantics: every implementation is called once; names are unique. Since 0.2.
    """


@hookspec
def dexonomy_register_executors(registry: ExecutorRegistry) -> None:
    """Add build executors, so that ``dexonomy build PLAN --executor NAME`` can run a build's
    units with them.

    Args:
        registry: ``registry.add(name, factory)`` where ``factory(options)`` takes a
            :class:`dexonomy_core.build.executor.ExecutorOptions` and returns an object with
            the :class:`dexonomy_core.build.executor.Executor` protocol.

    Call semantics: every implementation is called once; names are unique. Since 0.3.
    """


@hookspec
def dexonomy_register_commands(app: typer.Typer) -> None:
    """Add CLI sub-commands to the ``dexonomy`` Typer app.

    Args:
        app: the root Typer application; use ``app.command()`` or ``app.add_typer()``.

    Call semantics: called once when the CLI starts, so keep this cheap (no heavy imports).
    Since 0.1.
    """


@hookspec
def dexonomy_check_hand(hand: Any) -> list[CheckResult] | None:
    """Extra checks run by ``dexonomy hands check``.

    Args:
        hand: the loaded hand (:class:`dexonomy_core.hand.LoadedHand`): description, compiled
            MuJoCo model and spec.

    Returns:
        A list of :class:`dexonomy_core.registries.CheckResult` (or None for no checks).

    Call semantics: every implementation is called; the lists are concatenated in plugin
    order and shown as rows of the check table; any failed result fails the check. Since 0.1.
    """
