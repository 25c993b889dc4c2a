"""``report.md`` of a report folder: the paper's Table 4 layout for parts, Table 1 layout for objects, a
per-file table for meshes (each with F-score, normal consistency and program size), time per sample, failures
with their error, the worst samples by IoU and by F-score and the plots; published figures in a table of their
own."""

from __future__ import annotations

from pathlib import Path

from inference.evaluate import plots
from inference.evaluate.published import FAMILY_TITLES, NOT_AVAILABLE, OBJECTS, PARTS, Published
from inference.evaluate.results import read_results, read_run
from inference.evaluate.runner import PREVIEWS
from inference.evaluate.summary import RANKINGS, Summary, by_group, group_key, summarise, worst

REPORT = "report.md"
GALLERIES = {"iou": "gallery_worst.png", "fscore": "gallery_worst_fscore.png"}
RANKED = {"iou": "IoU", "fscore": "F-score at 1 %"}
PROTOCOL = ("Voxel IoU at 32³ on one grid over both shapes (solid occupancy, the surface's voxels plus "
            "those whose centre is inside, when both are closed meshes, surface occupancy otherwise; the "
            "mode of each sample is in results.jsonl). L2 Chamfer distance: "
            "{points:,} area-uniform points on each surface, both shapes scaled by the ground truth's bounding box "
            "into [-1,1]³, mean squared nearest-neighbour distance both ways, summed. A program that does not "
            "execute scores IoU 0 and is a failure. IoU means count failures as 0; CD means are over executed "
            "programs. F-score at 1 % of the longest side (τ = 0.02 in [-1,1]³) on the same points: precision = "
            "share of the program's surface within τ of the ground truth, recall = the other way; failures count 0. "
            "Normal consistency: mean |cos| between nearest-neighbour normals, both ways. Program size: numeric "
            "literals, characters, parts and calls (medians), and the literals' ratio to the reference program where "
            "one exists (a dataset sample's ground truth, a published program beside a mesh). All = mean over samples.")


def write_report(out_dir: str | Path) -> Path:
    """Write ``report.md`` and its PNG plots from the folder's run.json and results.jsonl; returns its path."""
    out = Path(out_dir)
    run = read_run(out)
    rows = sorted(read_results(out), key=lambda r: r["id"])
    level = run["level"]
    lines = [f"# Evaluation: {level}, method `{run['method']}`", ""]
    lines += _setup(run, rows)
    if not rows:
        lines += ["No samples evaluated yet."]
        path = out / REPORT
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        return path
    key = group_key(rows)
    groups = by_group(rows, _order(level))
    total = summarise(rows)
    if level == "meshes":
        lines += _file_table(rows, total)
    else:
        title = "Part reconstruction (the paper's Table 4 layout)" if level == "parts" else \
            "Object reconstruction (the paper's Table 1 layout)"
        lines += [f"## {title}: this run", ""] + _metric_table(groups, total, level)
        lines += _published(PARTS if level == "parts" else OBJECTS, list(groups), level)
    lines += _timing(groups, total, key)
    lines += _failures(rows, key)
    lines += _worst(rows, key, "iou") + _worst(rows, key, "fscore")
    plots.plot_groups(out / "by_group.png", groups, key)
    plots.plot_cd_histogram(out / "cd_histogram.png", rows)
    plots.plot_time(out / "time_per_sample.png", rows)
    for by in RANKINGS:
        plots.plot_gallery(out / GALLERIES[by], rows, out / PREVIEWS, key, by=by)
    lines += ["## Plots", "", f"![IoU and CD per {key}](by_group.png)", "", "![CD histogram](cd_histogram.png)", "",
              "![time per sample](time_per_sample.png)", ""]
    path = out / REPORT
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _order(level: str) -> list[str]:
    if level == "parts":
        return list(FAMILY_TITLES)
    if level == "objects":
        from inference.synthesis.pipeline import generators

        return list(generators("object"))
    return []


def _title(group: str, level: str) -> str:
    return FAMILY_TITLES.get(group, group) if level == "parts" else group


def _pct(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.2f}"


def _cd(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.3g}"


def _ratio(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _count(value: float | None) -> str:
    return "-" if value is None else f"{value:g}"


def _implausible(parts: list[str] | None) -> str:
    """The count of a sample's implausible parts and their names ('-' where its program did not execute)."""
    if parts is None:
        return "-"
    return str(len(parts)) + (f" ({', '.join(parts)})" if parts else "")


def _seconds(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _setup(run: dict, rows: list[dict]) -> list[str]:
    data = run.get("data")
    where = f"`{data}`" + (f", split `{run['split']}`" if run.get("split") else "") if data else "the files named"
    lines = [f"- data: {where}; {len(rows)} samples evaluated"
             + (f" (at most {run['limit']} per group)" if run.get("limit") else ""),
             f"- method `{run['method']}`, seed {run['seed']}, budget {run['budget_s']} s per sample, "
             f"{run['workers']} worker(s)",
             f"- protocol: {PROTOCOL.format(points=run['cd_points'])}".replace("32³", f"{run['voxels']}³"),
             f"- regenerate: `{run['command']}`", ""]
    return lines


def _metric_table(groups: dict[str, Summary], total: Summary, level: str) -> list[str]:
    names = list(groups)
    head = "| | " + " | ".join(_title(g, level) for g in names) + " | All |"
    rule = "|---" * (len(names) + 2) + "|"
    cells = [("IoU % ↑", lambda s: _pct(s.iou)), ("CD ×10⁻² ↓", lambda s: _cd(s.cd)),
             ("F-score@1% % ↑", lambda s: _pct(s.fscore)),
             ("normal consistency ↑", lambda s: _ratio(s.normal_consistency)),
             ("literals (median)", lambda s: _count(s.literals_median)),
             ("characters (median)", lambda s: _count(s.characters_median)),
             ("literals ÷ reference (median)", lambda s: _ratio(s.literals_ratio_median)),
             ("parts that fold or cross themselves", lambda s: str(s.implausible_parts)),
             ("samples", lambda s: str(s.samples)), ("failures", lambda s: str(s.failures)),
             ("occupancy (solid/surface)", lambda s: f"{s.modes.get('solid', 0)}/{s.modes.get('surface', 0)}")]
    body = [f"| {label} | " + " | ".join(cell(groups[g]) for g in names) + f" | {cell(total)} |"
            for label, cell in cells]
    if level == "objects":  # the paper's Table 1 lists CD first
        body[0], body[1] = body[1], body[0]
    return [head, rule, *body, ""]


def _published(references: tuple[Published, ...], names: list[str], level: str) -> list[str]:
    columns = list(dict.fromkeys([g for g in names if any(g in r.iou_percent for r in references)] +
                                 [g for r in references for g in r.iou_percent if g != "all"]))
    rows = [["method", "metric", *(_title(g, level) for g in columns), "All", "source"]]
    for ref in references:
        if ref.source == NOT_AVAILABLE:
            rows.append([ref.method, "", *(NOT_AVAILABLE for _ in columns), NOT_AVAILABLE,
                         "no published figure at hand"])
            continue
        for metric, table, fmt in (("IoU %", ref.iou_percent, "{:.2f}"), ("CD ×10⁻²", ref.cd_e2, "{:.3g}")):
            if table:
                rows.append([ref.method, metric, *(fmt.format(table[g]) if g in table else "-" for g in columns),
                             fmt.format(table["all"]) if "all" in table else "-", ref.source])
    lines = ["| " + " | ".join(row) + " |" for row in rows]
    lines.insert(1, "|---" * len(rows[0]) + "|")
    return ["### Published, on their own test set (not comparable with the rows above)", "", *lines, ""]


def _file_table(rows: list[dict], total: Summary) -> list[str]:
    lines = ["## Meshes: each file against its own surface (or its own points)", "",
             "| file | IoU % | F-score@1% % | normal cons. | CD ×10⁻² | parts | implausible | literals | characters "
             "| calls | literals ÷ ref. | seconds | occupancy | ok |", "|---" * 14 + "|"]
    for r in rows:
        lines.append(f"| {r['file']} | {_pct(r.get('iou') or 0.0)} | {_pct(r.get('fscore') or 0.0)} | "
                     f"{_ratio(r.get('normal_consistency'))} | {_cd(r.get('cd'))} | {r.get('parts', 0)} | "
                     f"{_implausible(r.get('implausible'))} | "
                     f"{_count(r.get('literals'))} | {_count(r.get('characters'))} | {_count(r.get('calls'))} | "
                     f"{_ratio(r.get('literals_ratio'))} | {_seconds(r.get('seconds'))} | {r.get('iou_mode') or '-'} "
                     f"| {'yes' if r.get('ok') else 'no'} |")
    lines.append(f"| **All** | {_pct(total.iou)} | {_pct(total.fscore)} | {_ratio(total.normal_consistency)} | "
                 f"{_cd(total.cd)} | | {total.implausible_parts} | {_count(total.literals_median)} (median) | "
                 f"{_count(total.characters_median)} (median) | | {_ratio(total.literals_ratio_median)} (median) | "
                 f"{_seconds(total.seconds_median)} (median) | | {total.samples - total.failures}/{total.samples} |")
    return lines + [""]


def _timing(groups: dict[str, Summary], total: Summary, key: str) -> list[str]:
    lines = ["## Time per sample (seconds: reconstruction + one execution of the program)", "",
             f"| {key} | median | p95 | mean | total |", "|---|---|---|---|---|"]
    if key != "file":
        for name, s in groups.items():
            lines.append(f"| {name} | {_seconds(s.seconds_median)} | {_seconds(s.seconds_p95)} | "
                         f"{_seconds(s.seconds_mean)} | {_seconds(s.seconds_total)} |")
    lines.append(f"| **All** | {_seconds(total.seconds_median)} | {_seconds(total.seconds_p95)} | "
                 f"{_seconds(total.seconds_mean)} | {_seconds(total.seconds_total)} |")
    return lines + [""]


def _failures(rows: list[dict], key: str) -> list[str]:
    failed = [r for r in rows if not r.get("ok")]
    lines = [f"## Failures: {len(failed)} of {len(rows)}", ""]
    if not failed:
        return lines + ["None.", ""]
    lines += [f"| id | {key} | error |", "|---|---|---|"]
    lines += [f"| {r['id']} | {r[key]} | {(r.get('error') or '').replace('|', '/')} |" for r in failed]
    return lines + [""]


def _worst(rows: list[dict], key: str, by: str) -> list[str]:
    lines = [f"## The 8 worst samples by {RANKED[by]}", "",
             f"| rank | id | {key} | IoU % | F-score@1% % | CD ×10⁻² | literals | program |", "|---" * 8 + "|"]
    for rank, r in enumerate(worst(rows, by=by), 1):
        program = f"[{r['program']}]({r['program']})" if r.get("program") else "-"
        lines.append(f"| {rank} | {r['id']} | {r[key]} | {_pct(r.get('iou') or 0.0)} | {_pct(r.get('fscore') or 0.0)} "
                     f"| {_cd(r.get('cd'))} | {_count(r.get('literals'))} | {program} |")
    return lines + ["", "Input points (blue) beside points on the reconstruction (orange):", "",
                    f"![the worst samples by {RANKED[by]}]({GALLERIES[by]})", ""]
