"""`make bench`: speed as ratios against baselines measured in the same run.

Prints a table and writes it as JSON. Never part of `make test`: timings are reported, not
asserted.
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

import numpy as np


def best_of(fn, repeat: int = 7) -> float:
    """Best wall time in seconds over `repeat` calls (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def best_of_pair(baseline, subject, repeat: int = 15) -> tuple[float, float]:
    """Best times of two functions measured alternately, so drift hits both alike."""
    baseline(), subject()
    base, subj = [], []
    for _ in range(repeat):
        for fn, times in ((baseline, base), (subject, subj)):
            start = time.perf_counter()
            fn()
            times.append(time.perf_counter() - start)
    return min(base), min(subj)


def bench_textures() -> list[dict]:
    from charcoal.textures import Gamma, build_bank, cet

    size, density = 1024, 1.0
    n = int(density * size * size)
    # The floor: the 2N uniform numbers the CET draws, in the dtype it draws them (float32).
    # Interleaved with the CET so both see the same machine state (allocator, caches).
    floor, one = best_of_pair(
        lambda: np.random.default_rng(0).random((2, n), dtype=np.float32),
        lambda: cet(Gamma(2.5), density, size, size),
    )
    rows = [
        {"name": "cet 1024x1024 density 1.0", "seconds": one, "baseline": "2N uniforms (float32)",
         "baseline_seconds": floor, "ratio": one / floor, "aim": "<= 4"},
    ]

    def cold_bank():
        with tempfile.TemporaryDirectory() as folder:
            build_bank(folder)

    cold = best_of(cold_bank, repeat=3)
    with tempfile.TemporaryDirectory() as folder:
        build_bank(folder)
        warm = best_of(lambda: build_bank(folder), repeat=5)
    rows.append({"name": "bank, cold (15 textures + PNG + manifest)", "seconds": cold, "aim": "< 1 s"})
    rows.append({"name": "bank, reused (hash check only)", "seconds": warm, "baseline": "bank cold",
                 "baseline_seconds": cold, "ratio": warm / cold})
    return rows


def print_table(rows: list[dict]) -> None:
    print(f"{'benchmark':48} {'seconds':>10} {'baseline s':>11} {'ratio':>7}  aim")
    for r in rows:
        base = f"{r['baseline_seconds']:.4f}" if "baseline_seconds" in r else ""
        ratio = f"{r['ratio']:.2f}" if "ratio" in r else ""
        print(f"{r['name']:48} {r['seconds']:10.4f} {base:>11} {ratio:>7}  {r.get('aim', '')}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="out/bench.json")
    parser.add_argument("--only", choices=["textures"], action="append")
    args = parser.parse_args(argv)
    rows = bench_textures()
    print_table(rows)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"machine": platform.platform(), "python": platform.python_version(),
                               "numpy": np.__version__, "results": rows}, indent=2))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
