# SPDX-License-Identifier: MIT
"""``fusesoc run`` called in the test's own process, on a fusesoc session that has read its libraries once: the
same command as the program runs after its start, which is most of a short run's time (a lint, a --setup)."""

from __future__ import annotations

from robobench.cores import fusesoc_session


def fusesoc_run(*arguments: str, session=None) -> int:
    """``fusesoc run ARGUMENTS`` on ``session`` (a Fusesoc; the project's libraries by default): 0, or the status
    it exits with. Its output goes to this process's stdout and stderr. The options fusesoc keeps in its
    configuration (--work-root, ...) hold for this run alone, as they would for one process."""
    from fusesoc.main import args_to_config, parse_args, run

    session = session or fusesoc_session()
    args = parse_args(["run", *arguments])
    settings = dict(vars(session.config))
    args_to_config(args, session.config)
    try:
        run(session, args)
    except SystemExit as stop:
        return stop.code if isinstance(stop.code, int) else 1
    finally:
        vars(session.config).clear()
        vars(session.config).update(settings)
    return 0
