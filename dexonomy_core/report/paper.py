"""The paper's reported numbers that our reports and benches set beside ours (Dexonomy, RSS 2025,
table "Statistics of Grasp Synthesis for the GRASP Taxonomy", Shadow hand)."""

PAPER_GROUP_GSR = {
    "normal": {"power": 0.242, "intermediate": 0.230, "precision": 0.360},
    "hard": {"power": 0.128, "intermediate": 0.066, "precision": 0.114},
}
"""Grasp success rate per taxonomy group, by validation friction."""
