#!/usr/bin/env python3
"""Writes the corpus of wrong-but-parseable projects (README.md).

    make_wrong_projects.py ALIDADE

simulates base.spec in the utm and the geocentric frame with
`ALIDADE simulate`, writes the block in the units a user writes
(image mm, angles degrees) into base/ (one file per record family), and
writes every case NN_name.adj (and the part files it edits,
NN_name.PART.adj) into this folder. expected.tsv, the table the test reads,
is written by hand.
"""
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEG = 180 / math.pi


def simulate(alidade, frame_lines, workdir):
    spec = open(os.path.join(HERE, "base.spec")).read()
    spec = "\n".join(l for l in spec.splitlines() if not l.startswith(("frame", "utm_zone")))
    path = os.path.join(workdir, "spec_" + frame_lines[0].split()[-1])
    with open(path, "w") as f:
        f.write(spec + "\n" + "\n".join(frame_lines) + "\n")
    out = path + ".out"
    subprocess.run([alidade, "simulate", path, "--out", out], check=True, capture_output=True)
    return [l.split() for l in open(os.path.join(out, "project.adj")) if l.strip() and l[0] != "#"]


def num(x, digits=6):
    return f"{x:.{digits}f}".rstrip("0").rstrip(".") if "." in f"{x:.{digits}f}" else f"{x}"


def keyed(tokens):
    return dict(t.split("=", 1) for t in tokens if "=" in t)


def user_units(records):
    """Records in the units of base/: lengths m, image mm, angles deg."""
    parts = {k: [] for k in ("sensors", "photos", "points", "images", "gps", "imu")}
    for r in records:
        name = r[0]
        if name == "camera":
            k = keyed(r[2:])
            parts["sensors"].append(f"camera {r[1]} c={float(k['c']) * 1e3:.3f} x0=0 y0=0")
        elif name in ("mount", "strip"):
            parts["sensors"].append(" ".join(r))
        elif name == "photo":
            k = keyed(r[2:])
            eo = [float(v) for v in k["eo"].split(",")]
            eo_text = ",".join([f"{v:.3f}" for v in eo[:3]] + [f"{v * DEG:.5f}" for v in eo[3:]])
            v = ",".join(f"{float(c):.3f}" for c in k["v"].split(","))
            parts["photos"].append(
                f"photo {r[1]} mount={k['mount']} strip={k['strip']} t={float(k['t']):.3f} "
                f"eo={eo_text} v={v}")
        elif name in ("point", "control", "check"):
            parts["points"].append(" ".join([name, r[1]] + [f"{float(v):.3f}" for v in r[2:5]]))
        elif name == "image":
            parts["images"].append(
                f"image {r[1]} {r[2]} {float(r[3]) * 1e3:.4f} {float(r[4]) * 1e3:.4f}")
        elif name == "gps":
            parts["gps"].append(" ".join(["gps", r[1]] + [f"{float(v):.3f}" for v in r[2:5]]))
        elif name == "imu":
            parts["imu"].append(" ".join(["imu", r[1]] + [f"{float(v) * DEG:.5f}" for v in r[2:5]]))
    return parts


UNITS = "units length=m image=mm angle=deg time=s"
BASE_FILES = ("sensors", "photos", "points", "images", "gps", "imu")


def write(path, lines, header=None):
    with open(path, "w") as f:
        if header:
            f.write(header + "\n")
        f.write("\n".join(lines) + "\n")


def case(name, comment, own=None, frame="frame utm 31N model=plane", extra=(), adjust="adjust snooping=on",
         estimate="estimate mount.m1.boresight", sigma="sigma image=3um gps=0.05 imu=0.003 control=0.02"):
    """NN_name.adj: the base project with `own` parts ({part: lines}) in place of base/."""
    own = own or {}
    lines = [f"# {line}" for line in comment.splitlines()]
    lines += [UNITS, f'title "{name}"', frame, sigma]
    for part in BASE_FILES:
        if part in own:
            # A part written as a user wrote it: no units record, the project's defaults apply.
            write(os.path.join(HERE, f"{name}.{part}.adj"), own[part])
            lines.append(f'include "{name}.{part}.adj"')
        else:
            lines.append(f'include "base/{part}.adj"')
    lines += list(extra) + [estimate, adjust]
    write(os.path.join(HERE, f"{name}.adj"), lines)


def edit(lines, record, change):
    """Each line of `record` through change(tokens) -> tokens or None (dropped)."""
    out = []
    for line in lines:
        tokens = line.split()
        if tokens[0] == record:
            tokens = change(tokens)
            if tokens is None:
                continue
        out.append(" ".join(tokens))
    return out


def scale_image(factor, offset=0.0, flip_y=False):
    def change(t):
        x, y = float(t[3]) * factor, float(t[4]) * factor
        return t[:3] + [f"{offset + x:.2f}", f"{(offset - y) if flip_y else y:.2f}"]
    return change


def main(alidade):
    with tempfile.TemporaryDirectory() as work:
        utm = user_units(simulate(alidade, ["frame = utm", "utm_zone = 31N"], work))
        ecef = user_units(simulate(alidade, ["frame = geocentric"], work))
    os.makedirs(os.path.join(HERE, "base"), exist_ok=True)
    for part in BASE_FILES:
        write(os.path.join(HERE, "base", f"{part}.adj"), utm[part],
              f"# Base block of the wrong projects (make_wrong_projects.py).\n{UNITS}")
    write(os.path.join(HERE, "base", "base.adj"),
          ["# The base block itself: it adjusts without a warning (the runner's own check).",
           UNITS, 'title "base"', "frame utm 31N model=plane",
           "sigma image=3um gps=0.05 imu=0.003 control=0.02"]
          + [f'include "{part}.adj"' for part in BASE_FILES]
          + ["estimate mount.m1.boresight", "adjust snooping=on"])
    images, imu, points, sensors, gps = utm["images"], utm["imu"], utm["points"], utm["sensors"], utm["gps"]
    angles = lambda f: (lambda t: t[:2] + [f"{f(float(v)):.5f}" for v in t[2:5]])

    case("01_image_pixels", "Image coordinates in pixels (12 um, origin at the corner) under image=mm.",
         {"images": edit(images, "image", scale_image(1 / 0.012, 9583.5, flip_y=True))})
    case("02_image_um", "Image coordinates in um under image=mm.",
         {"images": edit(images, "image", scale_image(1e3))})
    case("03_c_in_um", "The principal distance in um under image=mm (c=153000).",
         {"sensors": edit(sensors, "camera", lambda t: t[:2] + ["c=153000", "x0=0", "y0=0"])})
    case("04_c_in_m", "The principal distance in m under image=mm (c=0.153).",
         {"sensors": edit(sensors, "camera", lambda t: t[:2] + ["c=0.153", "x0=0", "y0=0"])})
    case("05_principal_point_corner", "The principal point measured from the format's corner.",
         {"sensors": edit(sensors, "camera", lambda t: t[:3] + ["x0=115.004", "y0=114.992"])})
    case("06_utm_in_geocentric", "UTM coordinates in a geocentric project.", frame="frame geocentric")
    case("07_geocentric_in_utm", "ECEF coordinates (points, GPS, eo) in a UTM project.",
         {"points": ecef["points"], "gps": ecef["gps"], "photos": ecef["photos"]})
    case("08_utm_in_local", "UTM coordinates in a local tangent-plane project.",
         frame="frame local 41.5 2.0 300")
    case("09_heading_gon", "IMU angles in gon under angle=deg.",
         {"imu": edit(imu, "imu", angles(lambda d: d / 0.9))})
    case("10_imu_radians", "IMU angles in radians under angle=deg.",
         {"imu": edit(imu, "imu", angles(lambda d: d / DEG))})
    case("11_roll_pitch_swapped", "IMU roll and pitch columns swapped.",
         {"imu": edit(imu, "imu", lambda t: t[:2] + [t[3], t[2], t[4]])})
    case("12_photo_without_images", "A photo with GPS and IMU whose image file lost its records.",
         {"images": edit(images, "image", lambda t: None if t[1] == "f1s1_03" else t)})
    case("13_point_not_measured", "A tie point whose ID the image records spell differently.",
         extra=["point T999 416500.000 4594800.000 300.000"])
    case("14_overlapping_estimates", "The boresight's kappa requested twice, once with a sigma.",
         estimate="estimate mount.m1.boresight\nestimate mount.m1.boresight.kappa "
                  "sigma.mount.m1.boresight.kappa=0.01")
    case("15_control_sigma_zero", "A control point with sigma 0 meant as the default.",
         {"points": edit(points, "control", lambda t: t + ["sigma=0"] if t[1] == "c1" else t)})
    case("16_vce_small_group", "Variance components with four control points (12 components).",
         adjust="adjust snooping=on vce=on")
    case("17_image_sigma_mm", "The image sigma meant in um but given without unit (3 = 3 mm).",
         sigma="sigma image=3 gps=0.05 imu=0.003 control=0.02", adjust="adjust snooping=off")
    case("18_gps_sigma_mm", "The GPS sigma meant in m but written in mm.",
         sigma="sigma image=3um gps=0.05mm imu=0.003 control=0.02", adjust="adjust snooping=off")
    case("19_too_few_iterations", "iterations=1: the adjustment stops before it converges.",
         adjust="adjust iterations=1 snooping=on")
    case("20_datum_without_control", "A datum transfer estimated without control points.",
         {"points": edit(points, "control", lambda t: ["point"] + t[1:])},
         extra=["datum_transfer estimate=shift,scale,rotation"])
    case("21_strip_shifts_without_control", "A GPS shift per strip estimated without control points.",
         {"points": edit(points, "control", lambda t: ["point"] + t[1:])},
         extra=["gps_drift scope=strip estimate=shift"])
    case("22_mirrored_photo", "The image y axis of one photo mirrored (y -> -y).",
         {"images": edit(images, "image",
                         lambda t: t[:4] + [f"{-float(t[4]):.4f}"] if t[1] == "f1s2_03" else t)})
    case("23_lever_arm_sign", "The lever arm's z with the wrong sign (antenna below the camera).",
         {"sensors": edit(sensors, "mount", lambda t: [x.replace("lever=0,0,1.2", "lever=0,0,-1.2")
                                                        for x in t])})
    case("24_gps_epochs_shifted", "GPS epochs assigned to the next photo of each strip.",
         {"gps": shift_gps(gps)})
    case("25_points_mislabelled_on_one_photo",
         "On one photo the operator labelled four points with each other's IDs (two pairs swapped).",
         {"images": mislabel(images, "f1s1_03", 2)})


def mislabel(images, photo, pairs):
    """The point IDs of the photo's first 2 * pairs image records swapped pairwise."""
    rows = [k for k, line in enumerate(images) if line.split()[1] == photo][:2 * pairs]
    out = [line.split() for line in images]
    for a, b in zip(rows[0::2], rows[1::2]):
        out[a][2], out[b][2] = out[b][2], out[a][2]
    return [" ".join(t) for t in out]


def shift_gps(gps):
    """Each gps record given the next photo's ID within its strip (the last one dropped)."""
    ids = [line.split()[1] for line in gps]
    out = []
    for k, line in enumerate(gps):
        t = line.split()
        if k + 1 < len(ids) and ids[k + 1].split("_")[0] == t[1].split("_")[0]:
            out.append(" ".join(["gps", ids[k + 1]] + t[2:]))
    return out


if __name__ == "__main__":
    main(sys.argv[1])
