"""robobench: the project's one command.

    robobench env             print the shell exports that let plain `fusesoc run` use the PyPI tools
    robobench run             build every open-flow target of the .core files, write reports/results.{csv,md},
                              add the results to the store, regenerate cores/README.md
    robobench parse PATH...   read tool reports (any vendor) into records: a table, or --json lines
    robobench import PATH...  add reports from another machine to the store under a design and toolchain name
    robobench goals           the apps' quality goals against reports/results.csv, written to reports/goals.md
    robobench regress         compare reports/results.csv with reports/baseline/: exit 1 on any regression
    robobench merge CSV...    join results tables of separate runs (CI matrix jobs) into reports/results.*
    robobench tables          the paper's Tables 1 to 4 from the store (Markdown, HTML, LaTeX, CSV)
    robobench report          plots and the one-page HTML report of reports/results.csv; --screenshot PNG
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

import pandas as pd

from robobench import cores_table, regress
from robobench.build import load_spec
from robobench.cache import build_or_reuse, changed_files, touched_by
from robobench.cores import REPOSITORY
from robobench.errors import ParseError, RobobenchError
from robobench.fileio import write_atomically
from robobench.goals import update_readme, write_goals
from robobench.matrix import VENDOR_PROGRAMS, open_flow_matrix, vendor_matrix
from robobench.parsers.common import with_device
from robobench.parsers.detect import parse_file, report_files
from robobench.plots import DEFAULT_COMPARE, write_plots
from robobench.progress import reporter
from robobench.records import RECORD_COLUMNS, Record
from robobench.report import REPORT_NAME, screenshot, write_report
from robobench.results import markdown_table, provenance, results_table, tidy, toolchain_of, write_results
from robobench.store import STORE_NAME, append, latest_runs
from robobench.store import load as load_store
from robobench.tables import write_tables
from robobench.toolchain import check_toolchain, shell_exports, tool_environment

PARSE_COLUMNS = ["file", "tool", "tool_version", "device", "resource", "native_name", "unit", "used", "available",
                 "percent", "parent", "clock", "fmax_mhz", "constraint_mhz", "met"]


def command_env(args: argparse.Namespace) -> int:
    check_toolchain()
    print(shell_exports(tool_environment()))
    return 0


def command_run(args: argparse.Namespace) -> int:
    check_toolchain()
    env = tool_environment()
    builds = open_flow_matrix(args.core, args.target)
    vendor = vendor_matrix(args.core, args.target)
    if args.toolchain:
        builds = [e for e in builds if toolchain_of(e.flow) in args.toolchain]
        vendor = [e for e in vendor if toolchain_of(e.flow) in args.toolchain]
    if args.family:
        wanted = {family.lower() for family in args.family}
        builds, vendor = ([e for e in entries if str(load_spec(e.core, e.target).family).lower() in wanted]
                          for entries in (builds, vendor))
    if args.changed_since:
        changed = changed_files(args.changed_since)
        builds, vendor = touched_by(builds, changed), touched_by(vendor, changed)
    if args.list:
        print(json.dumps([{"core": e.core, "design": e.core.split(":")[-1], "target": e.target, "flow": e.flow,
                           "program": VENDOR_PROGRAMS.get(e.flow)} for e in builds + vendor]))
        return 0
    if args.changed_since:
        print(f"{len(builds) + len(vendor)} builds read files changed since {args.changed_since}")
        if not builds + vendor:
            return 0
    skipped = 0
    for entry in vendor:  # built where the vendor's tool is on PATH
        program = VENDOR_PROGRAMS[entry.flow]
        if shutil.which(program):
            builds.append(entry)
        else:
            skipped += 1
            design = entry.core.split(":")[-1]
            print(json.dumps({"design": design, "target": entry.target, "flow": entry.flow, "status": "skipped",
                              "reason": f"{program} not found"}) if args.json
                  else f"skipped: {program} not found ({design} for {entry.target})")
    if not builds and skipped:
        return 0
    if not builds:
        raise RobobenchError("no build matches the --core/--target filters")
    specs = [load_spec(entry.core, entry.target) for entry in builds]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool, reporter(len(specs), as_json=args.json) as report:
        futures = [pool.submit(build_or_reuse, spec, env, not args.rebuild) for spec in specs]
        for future in as_completed(futures):
            report(future.result())
    outcomes = [future.result() for future in futures]  # the matrix's order, whatever finished first
    failed = sum(outcome.returncode != 0 for outcome in outcomes)
    table = results_table(outcomes, env["ROBOBENCH_YOSYS"])
    csv_path, md_path = write_results(table, args.reports)
    store = append(table, args.store)
    goals_path, goals_text = write_goals(table, args.reports)
    if not (args.core or args.target or args.toolchain or args.family or args.changed_since):
        write_atomically(REPOSITORY / "cores" / "README.md", cores_table.render(table))  # the whole library
        update_readme(REPOSITORY / "README.md", goals_text)
    latest = latest_runs(store)
    tables = write_tables(latest, args.reports / "tables")
    write_plots(latest, store, args.reports / "plots")
    page = write_report(table, args.reports / "plots", args.reports / "baseline", args.reports / REPORT_NAME)
    print(f"wrote {csv_path}, {md_path}, {goals_path}, {len(tables)} paper tables in {args.reports / 'tables'}, "
          f"the plots in {args.reports / 'plots'} and {page}; added {len(table)} rows to {args.store}",
          file=sys.stderr if args.json else sys.stdout)  # with --json, stdout is JSON lines only
    return 1 if failed else 0


def read_results(path: Path) -> pd.DataFrame:
    """A results table that `robobench run` wrote, or a clear error."""
    if not path.exists():
        raise RobobenchError(f"{path}: no results table; `robobench run` writes it")
    return pd.read_csv(path)


def command_regress(args: argparse.Namespace) -> int:
    baseline_csv = args.baseline / "results.csv"
    current = read_results(args.results)
    if args.update_baseline:
        write_atomically(baseline_csv, current.to_csv(index=False))
        print(f"baseline updated: {baseline_csv} ({len(current)} rows)")
        return 0
    if not baseline_csv.exists():
        raise RobobenchError(f"{baseline_csv}: no baseline; accept a run with --update-baseline")
    changes = regress.compare(current, pd.read_csv(baseline_csv), regress.load_rules(args.baseline / "rules.toml"))
    report = regress.render(changes)
    print(report, end="")
    if args.summary:
        with args.summary.open("a") as summary:  # GitHub's job summary is appended to, by design
            summary.write(report)
    return 1 if regress.failed(changes) else 0


def command_merge(args: argparse.Namespace) -> int:
    tables = []
    for path in args.tables:
        try:
            tables.append(pd.read_csv(path))
        except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as error:
            raise RobobenchError(f"{path}:0: expected a results table from robobench run: {error}") from None
    table = pd.concat(tables, ignore_index=True)
    csv_path, md_path = write_results(table, args.reports)
    goals_path, _ = write_goals(table, args.reports)
    print(f"merged {len(tables)} tables, {len(table)} rows: wrote {csv_path}, {md_path} and {goals_path}")
    return 0


def command_tables(args: argparse.Namespace) -> int:
    if not args.store.exists():
        raise RobobenchError(f"{args.store}: no results store; `robobench run` and `robobench import` write it")
    written = write_tables(latest_runs(load_store(args.store)), args.out)
    print(f"wrote {len(written)} files to {args.out}")
    return 0


def command_report(args: argparse.Namespace) -> int:
    results = read_results(args.results)
    store = load_store(args.store)
    try:
        write_plots(results, store if not store.empty else results, args.reports / "plots", tuple(args.compare))
    except ValueError as error:
        raise RobobenchError(str(error)) from None
    page = write_report(results, args.reports / "plots", args.reports / "baseline", args.reports / REPORT_NAME)
    print(f"wrote {page}")
    if args.screenshot:
        print(screenshot(page, args.screenshot))
    return 0


def command_goals(args: argparse.Namespace) -> int:
    path, text = write_goals(read_results(args.results), args.reports)
    print(text, end="")
    print(f"wrote {path}")
    return 0


def _parsed(paths: Sequence[Path], device: str | None) -> tuple[list[Record], list[str]]:
    """Records of every report under ``paths``, and one error line per file that did not parse."""
    records: list[Record] = []
    errors: list[str] = []
    files = report_files(paths)
    for missing in (p for p in paths if not p.exists()):
        errors.append(f"{missing}:0: expected a report file or directory, found nothing")
    for path in (f for f in files if f.exists()):
        try:
            found = parse_file(path)
        except ParseError as error:
            errors.append(str(error))
            continue
        records += [with_device(r, device) for r in found] if device else found
    if not files and not errors:
        errors.append(f"{' '.join(map(str, paths))}:0: expected report files, found none")
    return records, errors


def _print_errors(errors: list[str]) -> int:
    for line in errors:
        print(line, file=sys.stderr)
    return 2 if errors else 0


def command_parse(args: argparse.Namespace) -> int:
    records, errors = _parsed(args.paths, args.device)
    if args.json:
        for record in records:
            print(json.dumps(record.as_dict()))
    else:
        table = pd.DataFrame([r.as_dict() for r in records], columns=RECORD_COLUMNS)
        print(markdown_table(table, PARSE_COLUMNS), end="")
    return _print_errors(errors)


def command_import(args: argparse.Namespace) -> int:
    records, errors = _parsed(args.paths, args.device)
    if errors:
        return _print_errors([*errors, "robobench: nothing imported"])
    rows = tidy(records, args.design, args.target, args.toolchain, provenance())
    store = append(rows, args.store)
    print(f"imported {len(rows)} records of {args.design} ({args.toolchain}) into {args.store}: "
          f"{len(store)} rows in all")
    return 0


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="robobench", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = top.add_subparsers(dest="command", required=True)
    env = commands.add_parser("env", help="print shell exports for plain fusesoc use: eval \"$(robobench env)\"")
    env.set_defaults(func=command_env)
    run = commands.add_parser("run", help="build the open-flow designs and write the results table")
    run.add_argument("--core", action="append",
                     help="only this core (VLNV without version, or its last part: color_detect); repeatable")
    run.add_argument("--target", action="append", help="only this target; repeatable")
    run.add_argument("--toolchain", action="append",
                     help="only this toolchain: yosys+nextpnr, diamond, vivado or quartus; repeatable")
    run.add_argument("--family", action="append", help="only this device family: ECP5, iCE40, ...; repeatable")
    run.add_argument("--rebuild", action="store_true", help="build even what the cache says is unchanged")
    run.add_argument("--changed-since", metavar="GIT_REF",
                     help="only the builds whose files (sources, constraints, .core files) changed since GIT_REF")
    run.add_argument("--list", action="store_true", help="only list the matching builds, as JSON (for CI matrices)")
    run.add_argument("--json", action="store_true", help="report each finished build as a JSON line (for machines)")
    run.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1, help="builds in parallel")
    run.add_argument("--reports", type=Path, default=REPOSITORY / "reports", help="where results.csv/md go")
    run.add_argument("--store", type=Path, default=REPOSITORY / "reports" / STORE_NAME, help="results store")
    run.set_defaults(func=command_run)

    parse = commands.add_parser("parse", help="read tool reports into records")
    parse.add_argument("paths", nargs="+", type=Path, metavar="FILE_OR_DIR")
    parse.add_argument("--json", action="store_true", help="one JSON object per record and line")
    parse.add_argument("--device", help="the part, for reports that do not name it (yosys, nextpnr, icetime)")
    parse.set_defaults(func=command_parse)

    imports = commands.add_parser("import", help="add reports from another machine to the results store")
    imports.add_argument("paths", nargs="+", type=Path, metavar="FILE_OR_DIR")
    imports.add_argument("--design", required=True, help="the design the reports are of, e.g. follower_1cam")
    imports.add_argument("--toolchain", required=True, help="e.g. diamond, vivado, quartus")
    imports.add_argument("--target", help="the board or target name, e.g. nexys4ddr")
    imports.add_argument("--device", help="the part, for reports that do not name it")
    imports.add_argument("--store", type=Path, default=REPOSITORY / "reports" / STORE_NAME, help="results store")
    imports.set_defaults(func=command_import)

    goals = commands.add_parser("goals", help="the apps' quality goals, measured, beside the published numbers")
    goals.add_argument("--results", type=Path, default=REPOSITORY / "reports" / "results.csv",
                       help="a results table from robobench run")
    goals.add_argument("--reports", type=Path, default=REPOSITORY / "reports", help="where goals.md goes")
    goals.set_defaults(func=command_goals)

    gate = commands.add_parser("regress", help="compare a run with the committed baseline; exit 1 on a regression")
    gate.add_argument("--results", type=Path, default=REPOSITORY / "reports" / "results.csv", help="the run")
    gate.add_argument("--baseline", type=Path, default=REPOSITORY / "reports" / "baseline",
                      help="directory with results.csv and rules.toml")
    gate.add_argument("--update-baseline", action="store_true", help="accept the run as the new baseline")
    gate.add_argument("--summary", type=Path, help="also append the Markdown report here ($GITHUB_STEP_SUMMARY)")
    gate.set_defaults(func=command_regress)

    merge = commands.add_parser("merge", help="join results tables of separate runs into one")
    merge.add_argument("tables", nargs="+", type=Path, metavar="RESULTS_CSV")
    merge.add_argument("--reports", type=Path, default=REPOSITORY / "reports", help="where results.csv/md go")
    merge.set_defaults(func=command_merge)

    tables = commands.add_parser("tables", help="the paper's Tables 1 to 4 beside the published numbers")
    tables.add_argument("--store", type=Path, default=REPOSITORY / "reports" / STORE_NAME,
                        help="the results store: the latest run or import of each design x target x toolchain")
    tables.add_argument("--out", type=Path, default=REPOSITORY / "reports" / "tables", help="where they go")
    tables.set_defaults(func=command_tables)

    report = commands.add_parser("report", help="the plots and the one-page HTML report of a run")
    report.add_argument("--results", type=Path, default=REPOSITORY / "reports" / "results.csv")
    report.add_argument("--store", type=Path, default=REPOSITORY / "reports" / STORE_NAME, help="for the trends")
    report.add_argument("--reports", type=Path, default=REPOSITORY / "reports", help="where plots/ and the page go")
    report.add_argument("--screenshot", type=Path, metavar="PNG", help="render the page with headless Chromium")
    report.add_argument("--compare", nargs=2, default=list(DEFAULT_COMPARE), metavar="TOOLCHAIN",
                        help="the two toolchains of the Fig. 9 plot (yosys+nextpnr, diamond, vivado, quartus)")
    report.set_defaults(func=command_report)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except RobobenchError as error:
        print(f"robobench: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
