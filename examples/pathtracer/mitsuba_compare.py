#!/usr/bin/env python3
"""Paths per second and RMSE of Mitsuba 3 against vzorek's path tracer on the Cornell box.

Not run by CI. Needs `pip install mitsuba` (3.9, variant scalar_rgb) and a release build of
the path tracer. Both renderers draw the same scene: `mitsuba.cornell_box()` with a box pixel
filter, 256 x 256, max depth 8 (rr_depth 5, Mitsuba's default), and `scenes/cornell-box.json`,
which is that scene written out. Mitsuba renders with its `independent` and `ldsampler`
(Owen-scrambled (0, 2)-sequence) samplers, vzorek with each of `--samplers`.

    python3 examples/pathtracer/mitsuba_compare.py --spp 64 --reference-spp 2048 --rounds 3

prints one Markdown table row per renderer and sampler. The machine is shared, so the
renders are interleaved: every round renders every row once, in the same order, and the
table gives each row's median render time over the rounds (Mitsuba: `mi.render` only; vzorek:
the render time it prints, without scene loading or image writing), and the CPU seconds of
the same span (Mitsuba: getrusage around `mi.render`; vzorek: the render CPU time it prints,
read from /proc/self/stat around the sampling), so both sides are render time only. The reference is vzorek's own high-spp
render (independent sampler, a seed used nowhere else) and, for a cross-check, Mitsuba's at
--mitsuba-reference-spp; each RMSE is over every pixel and channel of the linear images.
"""

import argparse
import re
import resource
import subprocess
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
BINARY = REPO / "target" / "release" / "pathtracer"


def mitsuba_render(spp, seed=0, sampler="independent"):
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    scene_dict = mi.cornell_box()
    scene_dict["sensor"]["film"]["rfilter"] = {"type": "box"}
    scene_dict["sensor"]["film"]["width"] = 256
    scene_dict["sensor"]["film"]["height"] = 256
    scene_dict["sensor"]["sampler"] = {"type": sampler, "sample_count": spp}
    scene_dict["integrator"] = {"type": "path", "max_depth": 8}
    scene = mi.load_dict(scene_dict)
    cpu_start = cpu_seconds(resource.RUSAGE_SELF)
    start = time.perf_counter()
    image = mi.render(scene, spp=spp, seed=seed)
    seconds = time.perf_counter() - start
    cpu = cpu_seconds(resource.RUSAGE_SELF) - cpu_start
    return np.array(image)[:, :, :3].astype(np.float64), seconds, cpu


def cpu_seconds(who):
    usage = resource.getrusage(who)
    return usage.ru_utime + usage.ru_stime


def ours_render(spp, sampler, seed, out):
    command = [str(BINARY), "--quiet", "--spp", str(spp), "--sampler", sampler, "--seed", str(seed),
               "--width", "256", "--height", "256", "--max-depth", "8", "--output", str(out)]
    cpu_start = cpu_seconds(resource.RUSAGE_CHILDREN)
    result = subprocess.run(command, check=True, capture_output=True, text=True, cwd=REPO)
    cpu = cpu_seconds(resource.RUSAGE_CHILDREN) - cpu_start
    line = result.stdout.strip().splitlines()[-1]
    seconds = float(line.split(" s,")[0].split(",")[-1])
    # The binary measures the CPU time of the sampling itself (Linux: /proc/self/stat), like
    # mi.render's; elsewhere the whole process's (loading and writing included) stands in.
    render_cpu = re.search(r"render CPU ([0-9.]+) s", line)
    if render_cpu:
        cpu = float(render_cpu.group(1))
    import mitsuba as mi  # its bitmap reader handles EXR without another dependency

    image = np.array(mi.Bitmap(str(out)))[:, :, :3].astype(np.float64)
    return image, seconds, cpu, " ".join(command)


def rmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spp", type=int, default=64)
    parser.add_argument("--reference-spp", type=int, default=2048)
    parser.add_argument("--mitsuba-reference-spp", type=int, default=1024)
    parser.add_argument("--samplers", default="independent,sobol,halton")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--tmp", default="/tmp/vzorek-mitsuba-compare")
    args = parser.parse_args()
    tmp = Path(args.tmp)
    tmp.mkdir(parents=True, exist_ok=True)
    subprocess.run(["cargo", "build", "--release", "-p", "pathtracer"], check=True, cwd=REPO)

    reference, ref_seconds, _, ref_command = ours_render(args.reference_spp, "independent", 424242, tmp / "reference.exr")
    print(f"reference: {ref_command} ({ref_seconds:.1f} s)")
    mitsuba_reference, mref_seconds, _ = mitsuba_render(args.mitsuba_reference_spp, seed=777)
    print(f"Mitsuba reference: {args.mitsuba_reference_spp} spp ({mref_seconds:.1f} s); "
          f"RMSE between the two references {rmse(reference, mitsuba_reference):.5f}; "
          f"means {reference.mean(axis=(0, 1))} vs {mitsuba_reference.mean(axis=(0, 1))}")

    rows = [("Mitsuba 3 scalar_rgb", name) for name in ("independent", "ldsampler")]
    rows += [("vzorek pathtracer", name) for name in args.samplers.split(",")]
    times = {row: [] for row in rows}
    cpus = {row: [] for row in rows}
    images = {}
    for _ in range(args.rounds):
        for row in rows:
            renderer, name = row
            if renderer.startswith("Mitsuba"):
                image, seconds, cpu = mitsuba_render(args.spp, seed=1, sampler=name)
            else:
                image, seconds, cpu, _ = ours_render(args.spp, name, 1, tmp / f"ours-{name}.exr")
            times[row].append(seconds)
            cpus[row].append(cpu)
            images.setdefault(row, image)

    paths = 256 * 256 * args.spp
    median = {row: float(np.median(t)) for row, t in times.items()}
    cpu = {row: float(np.median(t)) for row, t in cpus.items()}
    print(f"{args.rounds} interleaved rounds. Wall: median render time (Mitsuba: mi.render; vzorek: "
          "its printed render time; neither includes scene loading or image writing). CPU: median "
          "user + system seconds of the render alone, every thread (Mitsuba: getrusage around "
          "mi.render; vzorek: its printed render CPU time, /proc/self/stat around the sampling), "
          "the ratio that a loaded machine disturbs least.")
    print("| renderer | sampler | spp | wall s (rounds) | M paths/s | CPU s | × Mitsuba independent (wall / CPU) | × Mitsuba ldsampler (wall / CPU) | × vzorek independent (wall / CPU) | RMSE vs vzorek ref | RMSE vs Mitsuba ref |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    ours = ("vzorek pathtracer", "independent")
    for row in rows:
        renderer, name = row
        seconds = median[row]
        rounds = ", ".join(f"{t:.2f}" for t in times[row])

        def versus(base):
            if base not in median:
                return "—"
            return f"{median[base] / seconds:.2f} / {cpu[base] / cpu[row]:.2f}"

        print(f"| {renderer} | {name} | {args.spp} | {seconds:.2f} ({rounds}) | {paths / seconds / 1e6:.3f} | "
              f"{cpu[row]:.2f} | {versus(rows[0])} | {versus(rows[1])} | {versus(ours)} | "
              f"{rmse(images[row], reference):.5f} | {rmse(images[row], mitsuba_reference):.5f} |")


if __name__ == "__main__":
    main()
