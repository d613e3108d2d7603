"""The paper's own numbers beside this testbed's, for ``drivevlm-sumo report``.

``paper_numbers.csv`` (shipped with the package) holds every cell of the paper's tables:
its LaTeX label, the row group (``condition``: a method category, a town or a density),
the method, the metric, mean and standard deviation as printed, and the line of the
paper's source it was read from. This module maps the report's rows (``run_model_name``:
``<reward>-<algo>``, ``-nrac``, the ablations' names) to the paper's methods and puts the
two side by side: per metric a column of this testbed's ``mean ± std`` and one of the
paper's. It also names the runs of each of the paper's training-curve figures and picks
the models its cross-town and density tables show.
"""

from __future__ import annotations

import math
from functools import cache

import pandas as pd

from drivevlm_sumo.evaluation.metrics import mean_pm
from drivevlm_sumo.resources import packaged

PAPER_NUMBERS = packaged("paper_numbers.csv")

# the report's rows (run_model_name) -> the paper's methods
METHODS = {
    "tirl-sac": "TIRL-SAC",
    "chen-sac": "Chen-SAC",
    "asap-ppo": "ASAP-PPO",
    "chatscene-ppo": "ChatScene-PPO",
    "revolve-sac": "Revolve",
    "revolve_auto-sac": "Revolve-auto",
    "vlm_sr-sac": "VLM-SR",
    "roboclip-sac": "RoboCLIP",
    "vlm_rm-sac": "VLM-RM",
    "lord-sac": "LORD",
    "vlm_rl-sac": "VLM-RL",
    "drivevlm-sac": "DriveVLM-RL",
    # retrained without reward after collision (§4.5; tab:extreme_train, tab:test)
    "drivevlm-sac-nrac": "DriveVLM-RL",
    "vlm_rl-sac-nrac": "VLM-RL",
    "chatscene-ppo-nrac": "ChatScene-PPO",
    # the ablations (tab:ablation; scenarios/train/drivevlm_sac_no_*.yaml)
    "drivevlm-sac-no-first-view": "w/o First-View",
    "drivevlm-sac-no-gating": "w/o Attentional Gating",
    "drivevlm-sac-no-synthesis": "w/o Reward Synthesis",
}
FULL_METHOD = "drivevlm-sac"  # the method the ablation and every figure compare with
ABLATION_FULL = "DriveVLM-RL (Full)"  # its row in tab:ablation
FOCUS = ("drivevlm-sac", "vlm_rl-sac")  # always in the cross-town and density tables

# the report's tables -> the paper's (LaTeX label) and the report's column that is the
# paper's row group there (None: the group is the method's category, shown as "group")
TABLES: dict[str, tuple[str, str | None]] = {
    "training": ("tab:carla_train", None),
    "test": ("tab:carla_test", None),
    "training_nrac": ("tab:extreme_train", None),
    "nrac": ("tab:test", None),
    "cross_town": ("tab:crosstown", "town"),  # towns 1-5
    "density": ("tab:density", "density"),  # empty, regular, dense
    "ablation": ("tab:ablation", None),
}

# the paper's training-curve figures ([main]-expert-binary ... [main]-vlm-driving): each
# group of baselines beside DriveVLM-RL, in the captions' words
FIGURES: dict[str, tuple[str, tuple[str, ...]]] = {
    "expert_binary": ("expert-designed binary reward baselines", ("tirl-sac",)),
    "expert_summation": (
        "expert-designed summation reward baselines",
        ("chen-sac", "asap-ppo", "chatscene-ppo"),
    ),
    "llm": ("LLM-designed reward baselines", ("revolve-sac", "revolve_auto-sac")),
    "vlm_robotic": (
        "VLM-based robotic reward baselines",
        ("vlm_sr-sac", "roboclip-sac", "vlm_rm-sac"),
    ),
    "vlm_driving": ("VLM-based autonomous driving reward baselines", ("lord-sac", "vlm_rl-sac")),
}
NRAC_FIGURE = ("the no-reward-after-collision setting", ("vlm_rl-sac-nrac", "chatscene-ppo-nrac"))


@cache
def paper_numbers() -> pd.DataFrame:
    """Every number of the paper's tables (``PAPER_NUMBERS``)."""
    return pd.read_csv(PAPER_NUMBERS, keep_default_na=False, na_values=[""])


def paper_method(table: str, model: str) -> str | None:
    """The paper's row for one of the report's models in ``table``, None if it has none."""
    if table == "ablation" and model == FULL_METHOD:
        return ABLATION_FULL
    return METHODS.get(model)


def paper_condition(column: str, value: str) -> str:
    """The paper's row group for a town (``town02`` -> ``Town 2``) or a density
    (``regular`` -> ``Regular``)."""
    if column == "town":
        return f"Town {int(str(value).removeprefix('town'))}"
    return str(value).capitalize()


def beside_paper(
    table: pd.DataFrame, name: str, by: tuple[str, ...], columns: tuple[str, ...]
) -> pd.DataFrame:
    """``table`` (one of the report's, ``<col>`` and ``<col>_std`` per metric) with the
    paper's numbers beside it: ``paper_method``, ``group`` (the paper's row group) and
    ``<col>_paper``, ``<col>_paper_std`` per metric (NaN where the paper has none), its
    rows in the paper's order, those the paper lacks last."""
    label, condition = TABLES[name]
    numbers = paper_numbers()
    numbers = numbers[numbers["table_label"] == label]
    rows = []
    for _, row in table.iterrows():
        method = paper_method(name, str(row["model"]))
        mine = numbers[numbers["method"] == method]
        if condition is not None:
            mine = mine[mine["condition"] == paper_condition(condition, row[condition])]
        out = row.to_dict()
        out["paper_method"] = method if len(mine) else None
        out["group"] = (
            mine["condition"].iloc[0] if len(mine) and condition is None else out.get("group")
        )
        out["_order"] = int(mine["line"].min()) if len(mine) else math.inf
        for c in columns:
            cell = mine[mine["metric"] == c]
            out[f"{c}_paper"] = float(cell["mean"].iloc[0]) if len(cell) else math.nan
            out[f"{c}_paper_std"] = float(cell["std"].iloc[0]) if len(cell) else math.nan
        rows.append(out)
    if not rows:
        return pd.DataFrame()
    keys = [b for b in by if b != "model"]
    result = pd.DataFrame(rows).sort_values([*keys, "_order", "model"], kind="stable")
    return result.drop(columns="_order").reset_index(drop=True)


def format_beside(table: pd.DataFrame, by: tuple[str, ...], columns: tuple[str, ...]) -> str:
    """Markdown of ``beside_paper``'s table: the keys, the paper's row, then per metric
    this testbed's value and the paper's (``—`` where the paper has none)."""
    keys = [b for b in by if b != "model"]
    if not keys and "group" in table and table["group"].notna().any():
        keys = ["group"]  # the paper's method category, as its table groups the rows
    head = [*keys, "model", "paper row", "seeds"]
    for c in columns:
        head += [c, f"{c} paper"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, row in table.iterrows():
        single = row.get("seeds", row.get("runs", 2)) == 1
        seeds = row.get("seeds", row.get("runs", ""))
        cells = ["" if pd.isna(row[k]) else str(row[k]) for k in keys]
        cells += [
            str(row["model"]),
            "—" if pd.isna(row["paper_method"]) else str(row["paper_method"]),
            str(seeds),
        ]
        for c in columns:
            cells.append(mean_pm(row[c], math.nan if single else row.get(f"{c}_std", math.nan)))
            cells.append(mean_pm(row[f"{c}_paper"], row[f"{c}_paper_std"], missing="—"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def headline_models(test: pd.DataFrame, baselines: int = 2) -> list[str]:
    """The models of the paper's cross-town and density tables: DriveVLM-RL, VLM-RL and
    the ``baselines`` other models with the highest test SR (ties: the lower AC)."""
    if len(test) == 0:
        return [m for m in FOCUS]
    others = test[~test["model"].isin(FOCUS)].sort_values(
        ["SR", "AC", "model"], ascending=[False, True, True], kind="stable"
    )
    return [m for m in FOCUS if m in set(test["model"])] + list(others["model"][:baselines])
