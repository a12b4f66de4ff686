#!/usr/bin/env python3
"""Paths per second and RMSE of Mitsuba 3 against vzorek's path tracer on the Cornell box.

Not run by CI. Needs `pip install mitsuba` (3.9, variant scalar_rgb) and a release build of
the path tracer. Both renderers draw the same scene: `mitsuba.cornell_box()` with a box pixel
filter and the independent sampler, 256 x 256, max depth 8 (rr_depth 5, Mitsuba's default),
and `scenes/cornell-box.json`, which is that scene written out.

    python3 examples/pathtracer/mitsuba_compare.py --spp 64 --reference-spp 4096

prints one Markdown table row per renderer. The reference is vzorek's own high-spp render
(independent sampler, a seed used nowhere else) and, for a cross-check, Mitsuba's at
--mitsuba-reference-spp; each RMSE is over every pixel and channel of the linear images.
"""

import argparse
import subprocess
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
BINARY = REPO / "target" / "release" / "pathtracer"


def mitsuba_render(spp, seed=0):
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    scene_dict = mi.cornell_box()
    scene_dict["sensor"]["film"]["rfilter"] = {"type": "box"}
    scene_dict["sensor"]["film"]["width"] = 256
    scene_dict["sensor"]["film"]["height"] = 256
    scene_dict["sensor"]["sampler"] = {"type": "independent", "sample_count": spp}
    scene_dict["integrator"] = {"type": "path", "max_depth": 8}
    scene = mi.load_dict(scene_dict)
    start = time.perf_counter()
    image = mi.render(scene, spp=spp, seed=seed)
    seconds = time.perf_counter() - start
    return np.array(image)[:, :, :3].astype(np.float64), seconds


def ours_render(spp, sampler, seed, out):
    command = [str(BINARY), "--quiet", "--spp", str(spp), "--sampler", sampler, "--seed", str(seed),
               "--width", "256", "--height", "256", "--max-depth", "8", "--output", str(out)]
    result = subprocess.run(command, check=True, capture_output=True, text=True, cwd=REPO)
    line = result.stdout.strip().splitlines()[-1]
    seconds = float(line.split(" s,")[0].split(",")[-1])
    import mitsuba as mi  # its bitmap reader handles EXR without another dependency

    image = np.array(mi.Bitmap(str(out)))[:, :, :3].astype(np.float64)
    return image, seconds, " ".join(command)


def rmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spp", type=int, default=64)
    parser.add_argument("--reference-spp", type=int, default=4096)
    parser.add_argument("--mitsuba-reference-spp", type=int, default=1024)
    parser.add_argument("--samplers", default="independent,halton")
    parser.add_argument("--tmp", default="/tmp/vzorek-mitsuba-compare")
    args = parser.parse_args()
    tmp = Path(args.tmp)
    tmp.mkdir(parents=True, exist_ok=True)
    subprocess.run(["cargo", "build", "--release", "-p", "pathtracer"], check=True, cwd=REPO)

    reference, ref_seconds, ref_command = ours_render(args.reference_spp, "independent", 424242, tmp / "reference.exr")
    print(f"reference: {ref_command} ({ref_seconds:.1f} s)")
    mitsuba_reference, mref_seconds = mitsuba_render(args.mitsuba_reference_spp, seed=777)
    print(f"Mitsuba reference: {args.mitsuba_reference_spp} spp ({mref_seconds:.1f} s); "
          f"RMSE between the two references {rmse(reference, mitsuba_reference):.5f}; "
          f"means {reference.mean(axis=(0, 1))} vs {mitsuba_reference.mean(axis=(0, 1))}")

    paths = 256 * 256 * args.spp
    mitsuba_image, mitsuba_seconds = mitsuba_render(args.spp, seed=1)
    mitsuba_rate = paths / mitsuba_seconds
    print("| renderer | sampler | spp | seconds | M paths/s | ratio to Mitsuba | RMSE vs vzorek ref | RMSE vs Mitsuba ref |")
    print("|---|---|---|---|---|---|---|---|")
    print(f"| Mitsuba 3 scalar_rgb | independent | {args.spp} | {mitsuba_seconds:.2f} | {mitsuba_rate / 1e6:.3f} | 1.00 | "
          f"{rmse(mitsuba_image, reference):.5f} | {rmse(mitsuba_image, mitsuba_reference):.5f} |")
    for sampler in args.samplers.split(","):
        image, seconds, _ = ours_render(args.spp, sampler, 1, tmp / f"ours-{sampler}.exr")
        rate = paths / seconds
        print(f"| vzorek pathtracer | {sampler} | {args.spp} | {seconds:.2f} | {rate / 1e6:.3f} | {rate / mitsuba_rate:.2f} | "
              f"{rmse(image, reference):.5f} | {rmse(image, mitsuba_reference):.5f} |")


if __name__ == "__main__":
    main()
