"""The ``meshcoder`` command line: one module per subcommand, each listed once in ``SUBCOMMANDS``."""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from collections.abc import Sequence

from app.cli import dataset, evaluate, generate, metrics, reconstruct, run, sample, train
from app.cli._common import InputError, ScriptFailed, folders_removed_on_failure
from shape_api.executor.process import WorkerStartError

# Each module has ``register(subparsers)``, which adds its parser and sets ``handler`` (args -> exit code).
SUBCOMMANDS = [run, sample, metrics, dataset, reconstruct, evaluate, train, generate]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="meshcoder",
        description="MeshCoder Studio command line: run shape programs, sample point clouds, compare shapes.",
    )
    subparsers = parser.add_subparsers(title="commands", metavar="COMMAND", required=True)
    for module in SUBCOMMANDS:
        module.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Parse ``argv`` (default: the process arguments), run the subcommand and return its exit code.

    Exit codes: 0 success, 1 the shape program failed, 2 bad input (usage, missing or unreadable file),
    130 Ctrl-C, 128 + N stopped by signal N (SIGTERM, SIGHUP; the worker is stopped first).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    main_thread = threading.current_thread() is threading.main_thread()  # only it may set signal handlers
    previous = {signum: signal.signal(signum, _stop) for signum in _STOP_SIGNALS} if main_thread else {}
    try:
        with folders_removed_on_failure():
            return int(args.handler(args))
    except Stopped as exc:  # the with-blocks on the way out have stopped the worker and removed its files
        print(f"meshcoder: stopped by {signal.Signals(exc.signum).name}", file=sys.stderr)
        return 128 + exc.signum
    except InputError as exc:
        print(f"meshcoder {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except ScriptFailed as exc:
        print(exc, file=sys.stderr)
        return 1
    except WorkerStartError as exc:
        print(f"meshcoder {args.command}: error: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2
    except MemoryError:
        print(f"meshcoder {args.command}: error: out of memory (ask for fewer points, voxels or samples)",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("meshcoder: interrupted", file=sys.stderr)
        return 130
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


_STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


class Stopped(BaseException):
    """SIGTERM or SIGHUP arrived: unwinds like Ctrl-C, so the worker is stopped and temp files removed."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


def _stop(signum: int, frame: object) -> None:
    for stop_signal in _STOP_SIGNALS:  # one clean stop: a second signal while unwinding is ignored
        signal.signal(stop_signal, signal.SIG_IGN)
    raise Stopped(signum)
