#!/usr/bin/env python3
"""Checks of vzorek's path tracer against Mitsuba 3 (variant scalar_rgb), run by CI.

`bash .ci/mitsuba.sh` installs Mitsuba in a virtual environment and runs this file; by hand:

    python3 examples/pathtracer/mitsuba_check.py            # every check
    python3 examples/pathtracer/mitsuba_check.py --only envmap-orientation
    python3 examples/pathtracer/mitsuba_check.py --list

Each check renders the same scene with both renderers and compares the linear images. A scene
is written once, in the path tracer's JSON format (examples/pathtracer/src/scene.rs), and
translated to a Mitsuba dict by `mitsuba_scene`, so a check states its scene in one place.
The path tracer's binary is `target/release/pathtracer` (built here with cargo unless
--no-build). Exit status 0 if every check passed; the last line is "N passed, N failed".

To add a check, write a function `def check_NAME(ctx) -> (bool, str)` decorated with
`@check("name")`: build a scene dict with the helpers below, render it with `ctx.ours(...)`
and `ctx.mitsuba(...)`, return whether it passed and the figures it measured.
"""

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
BINARY = REPO / "target" / "release" / "pathtracer"
CHECKS = {}


def check(name):
    """Registers a check under `name`."""

    def register(function):
        CHECKS[name] = function
        return function

    return register


# ---------------------------------------------------------------------------------------------
# Scene translation: the path tracer's JSON -> a Mitsuba 3 scene dict.


def _matrix(m):
    import mitsuba as mi

    return mi.ScalarTransform4f(np.array(m, dtype=np.float64))


def _rgb(value):
    return {"type": "rgb", "value": [float(c) for c in value]}


def _material(desc):
    if desc["type"] == "diffuse":
        return {"type": "diffuse", "reflectance": _rgb(desc["reflectance"])}
    if desc["type"] == "roughconductor" and desc.get("material", "none") in ("none", "conductor"):
        # GGX with visible-normal sampling (Mitsuba's default) and its separable Smith term,
        # which the path tracer's RoughConductor uses too.
        result = {"type": "roughconductor", "distribution": "ggx", "alpha": float(desc["alpha"]),
                  "specular_reflectance": _rgb(desc["specular_reflectance"])}
        if desc.get("material", "none") == "none":
            result["material"] = "none"
        else:
            result["eta"], result["k"] = _rgb(desc["eta"]), _rgb(desc["k"])
        return result
    raise NotImplementedError(
        f"material type {desc['type']!r} has no Mitsuba 3 equivalent in this translator "
        "(Mitsuba 3 has no Phong BRDF)"
    )


def _shape(desc, materials, scene_dir):
    kind = desc["type"]
    if kind in ("rectangle", "cube"):
        shape = {"type": kind, "to_world": _matrix(desc["to_world"])}
    elif kind == "sphere":
        shape = {"type": "sphere", "center": [float(c) for c in desc["center"]], "radius": float(desc["radius"])}
    elif kind == "obj":
        shape = {"type": "obj", "filename": str((scene_dir / desc["filename"]).resolve()), "face_normals": True}
        if desc.get("to_world") is not None:
            shape["to_world"] = _matrix(desc["to_world"])
    else:
        raise NotImplementedError(f"shape type {kind!r}")
    shape["bsdf"] = _material(materials[desc["material"]])
    if desc.get("emission") is not None:
        shape["emitter"] = {"type": "area", "radiance": _rgb(desc["emission"])}
    return shape


def _environment(desc, scene_dir):
    if desc["type"] == "constant":
        return {"type": "constant", "radiance": _rgb(desc["radiance"])}
    if desc["type"] == "latlong":
        # The path tracer's `latlong` is defined as Mitsuba's `envmap` with no to_world.
        return {"type": "envmap", "filename": str((scene_dir / desc["filename"]).resolve()),
                "scale": float(desc.get("scale", 1.0))}
    raise NotImplementedError(f"environment type {desc['type']!r}")


def mitsuba_scene(scene, scene_dir, spp, width=None, height=None, max_depth=None):
    """The Mitsuba dict of a path-tracer scene (a parsed JSON dict), box pixel filter,
    independent sampler, `path` integrator with the scene's max_depth and rr_depth."""
    camera = scene["camera"]
    integrator = scene.get("integrator", {})
    result = {
        "type": "scene",
        "integrator": {
            "type": "path",
            "max_depth": int(max_depth or integrator.get("max_depth", 8)),
            "rr_depth": int(integrator.get("rr_depth", 5)),
        },
        "sensor": {
            "type": "perspective",
            "to_world": _matrix(camera["to_world"]),
            "fov": float(camera["fov_degrees"]),
            "fov_axis": camera.get("fov_axis", "smaller"),
            "film": {
                "type": "hdrfilm",
                "width": int(width or camera["width"]),
                "height": int(height or camera["height"]),
                "rfilter": {"type": "box"},
                "pixel_format": "rgb",
            },
            "sampler": {"type": "independent", "sample_count": int(spp)},
        },
    }
    for i, shape in enumerate(scene["shapes"]):
        result[f"shape-{i}"] = _shape(shape, scene["materials"], scene_dir)
    if scene.get("environment") is not None:
        result["environment"] = _environment(scene["environment"], scene_dir)
    return result


# ---------------------------------------------------------------------------------------------
# Rendering.


class Context:
    """Where the checks write their files, and the two renderers."""

    def __init__(self, tmp):
        self.tmp = tmp
        self.tmp.mkdir(parents=True, exist_ok=True)

    def write_scene(self, name, scene):
        path = self.tmp / f"{name}.json"
        path.write_text(json.dumps(scene, indent=1))
        return path

    def ours(self, scene_path, spp, seed, width=None, height=None, max_depth=None, sampler="independent"):
        """Renders with vzorek's path tracer; returns (image H x W x 3 float64, seconds)."""
        out = self.tmp / f"{Path(scene_path).stem}-ours-{spp}-{seed}.exr"
        command = [str(BINARY), "--quiet", "--scene", str(scene_path), "--spp", str(spp),
                   "--sampler", sampler, "--seed", str(seed), "--output", str(out)]
        for flag, value in (("--width", width), ("--height", height), ("--max-depth", max_depth)):
            if value is not None:
                command += [flag, str(value)]
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True, text=True, cwd=REPO)
        seconds = time.perf_counter() - start
        return read_exr(out), seconds

    def mitsuba(self, scene_path, spp, seed, width=None, height=None, max_depth=None):
        """Renders the same scene with Mitsuba 3 scalar_rgb; returns (image, seconds)."""
        import mitsuba as mi

        scene_path = Path(scene_path)
        scene = json.loads(scene_path.read_text())
        loaded = mi.load_dict(mitsuba_scene(scene, scene_path.parent, spp, width, height, max_depth))
        start = time.perf_counter()
        image = mi.render(loaded, spp=spp, seed=seed)
        seconds = time.perf_counter() - start
        return np.array(image)[:, :, :3].astype(np.float64), seconds


def read_exr(path):
    import mitsuba as mi  # its bitmap reader handles EXR without another dependency

    return np.array(mi.Bitmap(str(path)))[:, :, :3].astype(np.float64)


def write_exr(path, rgb):
    import mitsuba as mi

    mi.Bitmap(np.ascontiguousarray(rgb, dtype=np.float32), mi.Bitmap.PixelFormat.RGB).write(str(path))


def rmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)))


def flat_pixels(image, tolerance=0.05):
    """The pixels whose 3 x 3 neighbourhood (at the border: what exists of it) varies by at
    most `tolerance` in every channel, relative to the neighbourhood's largest channel value."""
    padded = np.pad(image, ((1, 1), (1, 1), (0, 0)), mode="edge")
    h, w = image.shape[:2]
    shifted = np.stack([padded[1 + dy:1 + dy + h, 1 + dx:1 + dx + w] for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
    spread = (shifted.max(axis=0) - shifted.min(axis=0)).max(axis=2)
    return spread <= tolerance * np.maximum(shifted.max(axis=(0, 3)), 1e-6)


def camera_looking(forward, up, fov, width, height):
    """A camera block whose local +z is `forward`, +y `up`, +x toward the image's left (the
    path tracer's and Mitsuba's perspective convention), at the origin."""
    forward = np.asarray(forward, dtype=np.float64)
    forward /= np.linalg.norm(forward)
    left = np.cross(up, forward)
    left /= np.linalg.norm(left)
    true_up = np.cross(forward, left)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2] = left, true_up, forward
    return {"to_world": m.tolist(), "fov_degrees": fov, "fov_axis": "x", "width": width, "height": height}


# ---------------------------------------------------------------------------------------------
# The checks.


def asymmetric_latlong(width=128, height=64):
    """Four coloured quarters along u (red, green, blue, yellow), each brighter toward the
    bottom in four steps (so a flip in v shows), and a white marker in the red quarter's upper
    half: a map that no rotation or mirror maps onto itself."""
    colours = np.array([[1.0, 0.05, 0.05], [0.05, 1.0, 0.05], [0.05, 0.05, 1.0], [1.0, 1.0, 0.05]])
    u = (np.arange(width) + 0.5) / width
    v = (np.arange(height) + 0.5) / height
    quarter = np.minimum((u * 4).astype(int), 3)
    band = np.minimum((v * 4).astype(int), 3)
    image = colours[quarter][None, :, :] * (0.5 + 0.5 * band)[:, None, None]
    marker_u = (u >= 0.10) & (u < 0.16)
    marker_v = (v >= 0.25) & (v < 0.375)
    image[np.ix_(marker_v, marker_u)] = [4.0, 4.0, 4.0]
    return image


@check("envmap-orientation")
def check_envmap_orientation(ctx):
    """The latlong environment shows a map as Mitsuba's `envmap` does: several views of an
    asymmetric map, directly seen (max_depth 1), compared per pixel."""
    write_exr(ctx.tmp / "asymmetric.exr", asymmetric_latlong())
    views = {
        "minus-z": ([0, 0, -1], [0, 1, 0]),
        "plus-x": ([1, 0, 0], [0, 1, 0]),
        "plus-z": ([0, 0, 1], [0, 1, 0]),
        "up": ([0, 1, 0], [0, 0, -1]),
        "down": ([0, -1, 0], [0, 0, -1]),
    }
    passed, lines = True, []
    for name, (forward, up) in views.items():
        scene = {
            "camera": camera_looking(forward, up, 100.0, 64, 48),
            "integrator": {"max_depth": 1},
            "materials": {},
            "shapes": [],
            "environment": {"type": "latlong", "filename": "asymmetric.exr"},
        }
        path = ctx.write_scene(f"envmap-{name}", scene)
        ours, _ = ctx.ours(path, spp=16, seed=1)
        theirs, _ = ctx.mitsuba(path, spp=16, seed=1)
        # Mitsuba filters the map bilinearly, the path tracer looks up the nearest texel, so
        # pixels on a colour edge differ by design. Compared are the pixels whose 3 x 3
        # neighbourhood is flat (within 5 %) in both images; there the two must agree within
        # 5 % in 99 % of the pixels, and at least half the image must be compared. (Rotated or
        # mirrored maps differ in more than a third of the flat pixels.)
        flat = flat_pixels(ours) & flat_pixels(theirs)
        relative = np.abs(ours - theirs).sum(axis=2) / np.maximum(theirs.sum(axis=2), 1e-3)
        bad = float(np.mean(relative[flat] > 0.05)) if flat.any() else 1.0
        ok = bad <= 0.01 and flat.mean() >= 0.5
        passed &= ok
        lines.append(f"view {name}: {100 * bad:.2f} % of the {int(flat.sum())} flat pixels differ by > 5 % "
                     f"(limit 1 %){'' if ok else '  FAIL'}")
    return passed, "\n".join(lines)


def compare_with_mitsuba(ctx, path, width, height, spp, reference_spp, seeds, rmse_limit):
    """Renders `path` `seeds` times at `spp` with both renderers and once with Mitsuba at
    `reference_spp`; returns (passed, text). Passes if our mean is within 1 % of the reference
    in every channel and our pooled RMSE against it at most `rmse_limit` x Mitsuba's.

    The RMSE is the root of the mean squared error over the seeds of each renderer, over the
    pixels that do not see the light directly (reference below 1 in every channel): a pixel
    on the light's edge has the variance of its partial coverage (about 20 times that of the
    rest), identical for both renderers, and would only add noise to the ratio."""
    reference, ref_seconds = ctx.mitsuba(path, reference_spp, seed=1000, width=width, height=height)
    mask = np.all(reference < 1.0, axis=2)
    ours_sq, theirs_sq, ours_sum, seconds, their_seconds = 0.0, 0.0, 0.0, 0.0, 0.0
    for seed in range(1, seeds + 1):
        ours, ours_seconds = ctx.ours(path, spp, seed=seed, width=width, height=height)
        theirs, theirs_time = ctx.mitsuba(path, spp, seed=seed, width=width, height=height)
        ours_sq += np.mean(((ours - reference) ** 2)[mask])
        theirs_sq += np.mean(((theirs - reference) ** 2)[mask])
        ours_sum = ours_sum + ours.mean(axis=(0, 1))
        seconds += ours_seconds
        their_seconds += theirs_time
    ref_mean, ours_mean = reference.mean(axis=(0, 1)), ours_sum / seeds
    mean_error = np.abs(ours_mean / ref_mean - 1.0)
    our_rmse, their_rmse = np.sqrt(ours_sq / seeds), np.sqrt(theirs_sq / seeds)
    ok_mean = bool(np.all(mean_error <= 0.01))
    ok_rmse = bool(our_rmse <= rmse_limit * their_rmse)
    paths = seeds * spp * width * height
    text = (f"mean RGB ours ({seeds} x {spp} spp) {np.round(ours_mean, 5)} vs Mitsuba {reference_spp} spp "
            f"{np.round(ref_mean, 5)}: relative error {np.round(100 * mean_error, 3)} % (limit 1 %)"
            f"{'' if ok_mean else '  FAIL'}\n"
            f"RMSE at {spp} spp against the reference, {int(mask.sum())} pixels: ours {our_rmse:.5f}, "
            f"Mitsuba {their_rmse:.5f}, ratio {our_rmse / their_rmse:.3f} (limit {rmse_limit})"
            f"{'' if ok_rmse else '  FAIL'}; reference {ref_seconds:.1f} s, ours {seconds:.1f} s in all "
            f"({paths / seconds / 1e6:.2f} M paths/s with process start-up), Mitsuba {their_seconds:.1f} s")
    return ok_mean and ok_rmse, text


@check("cornell-box")
def check_cornell_box(ctx, width=64, height=64, spp=32, reference_spp=2048, seeds=16):
    """Area-light transport (the d²/cos conversion, the light pmf, MIS) against Mitsuba: the
    Cornell box at 64 x 64, independent sampler in both. Passes if the image mean is within
    1 % of Mitsuba's 2048-spp reference in every channel, and the RMSE of our 32-spp renders
    against that reference is at most 1.15 x Mitsuba's own 32-spp RMSE.

    The squared error is heavy-tailed (a rare long path): the ratio for one 64-spp render
    ranges over 0.82-1.48 across 12 seeds, so it is pooled over 16 renders of each, and the
    limit is 1.15 (see `compare_with_mitsuba`)."""
    path = REPO / "scenes" / "cornell-box.json"
    return compare_with_mitsuba(ctx, path, width, height, spp, reference_spp, seeds, rmse_limit=1.15)


@check("cornell-rough")
def check_cornell_rough(ctx, width=64, height=64, spp=32, reference_spp=2048, seeds=16):
    """GGX rough conductors (α = 0.1 and 0.3, Fresnel off) and solid-angle light sampling
    against Mitsuba's roughconductor: scenes/cornell-rough.json at 64 x 64, independent
    sampler in both. Passes if the mean is within 1 % of Mitsuba's 2048-spp reference in
    every channel and our 32-spp RMSE is no worse than Mitsuba's own within the noise of the
    pooled estimate: ratio at most 1.1. (The path tracer samples the bounded VNDF and, for
    near lights, the light by solid angle, Mitsuba the full VNDF and the light by area; both
    renderers' error is dominated by the same caustic paths diffuse -> metal -> light. The
    ratio was 0.992 and, after a change of the sampler's streams alone, 1.034: a limit of 1.0
    would be a coin toss, so the margin is the Cornell box check's kind of allowance.)"""
    path = REPO / "scenes" / "cornell-rough.json"
    return compare_with_mitsuba(ctx, path, width, height, spp, reference_spp, seeds, rmse_limit=1.1)


# ---------------------------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="comma-separated check names")
    parser.add_argument("--list", action="store_true", help="print the check names and exit")
    parser.add_argument("--no-build", action="store_true", help="do not run cargo build")
    parser.add_argument("--tmp", default=str(REPO / "target" / "mitsuba-check"))
    args = parser.parse_args()
    if args.list:
        for name, function in CHECKS.items():
            print(f"{name}: {function.__doc__.split(chr(10))[0]}")
        return 0
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    names = args.only.split(",") if args.only else list(CHECKS)
    unknown = [n for n in names if n not in CHECKS]
    if unknown:
        parser.error(f"unknown checks {unknown}; --list shows them")
    if not args.no_build:
        subprocess.run(["cargo", "build", "--release", "-p", "pathtracer"], check=True, cwd=REPO)
    ctx = Context(Path(args.tmp))
    passed = failed = 0
    for name in names:
        start = time.perf_counter()
        ok, text = CHECKS[name](ctx)
        seconds = time.perf_counter() - start
        print(f"{'ok' if ok else 'FAILED'}: {name} ({seconds:.1f} s)")
        for line in text.splitlines():
            print(f"    {line}")
        passed += ok
        failed += not ok
    print(f"mitsuba: {passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
