"""Python-side timings of the bindings against the Rust criterion figures of
crates/tyre/benches/steady.rs, measured in the same run (issue 16's benchmarks):

* the overhead of one `Tyre.steady` call against the Rust `steady::solve`
  (`steady_straight/exact`: passenger tyre, P = 300 N, ε = 1°, 10 m/s; target ≤ 2×);
* a vectorised `Tyre.sweep` of 10⁵ points (1000 slip angles in [−5°, 5°] × 100 loads in
  [50, 500] N, the bench's grid) against the parallel Rust sweep (`steady_sweep_1e5/exact`;
  target: throughput within 10 %).

Medians throughout (timeit repeats; criterion's `median`). The Python side is timed before and
after the criterion run and the lower median kept, since the machine may be shared. Needs the
package installed (`pip install ./crates/tyre-py`) and cargo.

Run from the repository root: python crates/tyre-py/benches/bench_steady.py [--no-cargo]
(`--no-cargo` reads the criterion results of an earlier `cargo bench` instead of running it).
"""

import json
import statistics
import subprocess
import sys
import timeit
from pathlib import Path

import numpy as np

import tyre

REPO = Path(__file__).resolve().parents[3]
CRITERION = ["cargo", "bench", "-p", "tyre", "--bench", "steady", "--",
             "--warm-up-time", "1", "--measurement-time", "3"]


def python_figures():
    t = tyre.Tyre.preset("passenger")
    calls = 2000
    single = timeit.repeat(lambda: t.steady(load=300, slip_angle_deg=1), number=calls, repeat=9)
    eps = np.linspace(-5.0, 5.0, 1000)[:, None]
    loads = np.linspace(50.0, 500.0, 100)[None, :]
    assert t.sweep(load=loads, slip_angle_deg=eps, progress=False)["F2"].size == 100_000
    sweep = timeit.repeat(lambda: t.sweep(load=loads, slip_angle_deg=eps, progress=False),
                          number=1, repeat=5)
    return statistics.median(single) / calls, statistics.median(sweep)


def criterion_median(group, bench):
    path = REPO / "target" / "criterion" / group / bench / "new" / "estimates.json"
    return json.loads(path.read_text())["median"]["point_estimate"] * 1e-9  # ns → s


def main():
    before = python_figures()
    if "--no-cargo" not in sys.argv:
        subprocess.run(CRITERION, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    after = python_figures()
    py_single, py_sweep = min(before[0], after[0]), min(before[1], after[1])
    rust_single = criterion_median("steady_straight", "exact")
    rust_sweep = criterion_median("steady_sweep_1e5", "exact")
    figures = {
        "python_steady_call_s": py_single,
        "rust_steady_solve_s": rust_single,
        "steady_call_ratio": py_single / rust_single,
        "python_sweep_1e5_s": py_sweep,
        "rust_sweep_1e5_s": rust_sweep,
        "sweep_throughput_ratio": rust_sweep / py_sweep,
    }
    print(f"one steady state:  Python {py_single * 1e6:8.2f} µs  Rust {rust_single * 1e6:8.2f} µs"
          f"  ratio {figures['steady_call_ratio']:.2f} (target ≤ 2)")
    print(f"sweep of 10^5:     Python {py_sweep:8.3f} s   Rust {rust_sweep:8.3f} s"
          f"   throughput ratio {figures['sweep_throughput_ratio']:.3f} (target ≥ 0.9)")
    print(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
