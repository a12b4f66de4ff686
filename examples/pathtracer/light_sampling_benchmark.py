#!/usr/bin/env python3
"""Solid-angle against area light sampling at equal time, on the path tracer's own images.

    target/mitsuba-venv/bin/python examples/pathtracer/light_sampling_benchmark.py

(the venv of `.ci/mitsuba.sh`, for numpy and Mitsuba's EXR reader). For each scene: a
4096-spp area-sampled reference at 128 x 128 (independent sampler), then `--seeds` renders of
64 spp with each strategy, interleaved so that both see the same machine load. Reports per
strategy the RMSE against the reference (pixels not seeing the light), the wall time, and the
RMSE ratio at equal time, (RMSE_sa / RMSE_area) * sqrt(t_sa / t_area): the RMSE falls as
1/sqrt(time), so this is the ratio the solid-angle renders would have if given the area
renders' time. Below 1, solid-angle sampling wins.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mitsuba_check as mc  # noqa: E402  (the renderer wrappers and the EXR reader)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--spp", type=int, default=64)
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--scenes", default="cornell-box.json,cornell-rough.json")
    args = parser.parse_args()
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    ctx = mc.Context(mc.REPO / "target" / "light-sampling-benchmark")
    for name in args.scenes.split(","):
        path = mc.REPO / "scenes" / name
        size = args.size
        reference = ours(ctx, path, 4096, 999, size, "area")[0]
        mask = np.all(reference < 1.0, axis=2)
        sq = {"area": 0.0, "solid-angle": 0.0}
        seconds = {"area": 0.0, "solid-angle": 0.0}
        for seed in range(1, args.seeds + 1):
            for mode in ("area", "solid-angle"):
                image, t = ours(ctx, path, args.spp, seed, size, mode)
                sq[mode] += np.mean(((image - reference) ** 2)[mask])
                seconds[mode] += t
        rmse = {m: np.sqrt(sq[m] / args.seeds) for m in sq}
        ratio = rmse["solid-angle"] / rmse["area"] * np.sqrt(seconds["solid-angle"] / seconds["area"])
        print(f"{name}: {args.seeds} x {args.spp} spp at {size}^2 each; "
              f"area RMSE {rmse['area']:.5f} in {seconds['area']:.2f} s, "
              f"solid angle RMSE {rmse['solid-angle']:.5f} in {seconds['solid-angle']:.2f} s; "
              f"RMSE ratio at equal spp {rmse['solid-angle'] / rmse['area']:.3f}, at equal time {ratio:.3f}")


def ours(ctx, path, spp, seed, size, mode):
    """One render with the given light sampling (a copy of Context.ours with the flag)."""
    import subprocess
    import time

    out = ctx.tmp / f"{Path(path).stem}-{mode}-{spp}-{seed}.exr"
    command = [str(mc.BINARY), "--quiet", "--scene", str(path), "--spp", str(spp), "--sampler", "independent",
               "--seed", str(seed), "--width", str(size), "--height", str(size), "--light-sampling", mode,
               "--output", str(out)]
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, text=True, cwd=mc.REPO)
    return mc.read_exr(out), time.perf_counter() - start


if __name__ == "__main__":
    main()
