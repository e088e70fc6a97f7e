#!/usr/bin/env python3
"""Start-up time of a command: runs it N times (stdout and stderr to
/dev/null) and prints the median, quartiles and minimum wall time.

    bench/startup_time.py [-n 100] build/src/cli/fgcontrol-cli list-types

The figure includes the fork and exec of this script's subprocess call;
`/bin/true` measured the same way gives that floor.
"""
import argparse
import statistics
import subprocess
import sys
import time


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", "--runs", type=int, default=100, help="number of runs (default 100)")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="the command and its arguments")
    args = parser.parse_args()
    if not args.command or args.runs < 1:
        parser.error("give a command and at least one run")
    seconds = []
    for _ in range(args.runs):
        start = time.perf_counter()
        result = subprocess.run(args.command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        seconds.append(time.perf_counter() - start)
        if result.returncode != 0:
            print(f"{args.command[0]}: exit status {result.returncode}", file=sys.stderr)
            return 1
    seconds.sort()
    q1, median, q3 = statistics.quantiles(seconds, n=4) if len(seconds) > 1 else (seconds[0],) * 3
    print(f"runs {len(seconds)}  median {median * 1e3:.2f} ms  quartiles {q1 * 1e3:.2f} / {q3 * 1e3:.2f} ms"
          f"  min {seconds[0] * 1e3:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
