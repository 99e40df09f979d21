#!/usr/bin/python3
"""How evenly a dataset covers the poses a navigation goal can take, from the data and the map alone.

    /usr/bin/python3 bench/dataset_coverage.py DATA.h5 MAP.yaml|MAP_NAME [--box NAME X0 X1 Y0 Y1 ...] [--facing]

Poses are every 0.25 m of the navigable space the data reaches (clearance of at least the dataset's agent
radius; the components that hold a frame) facing 12 headings. A pose's cover is the dataset's frames within 0.5 m and 30 degrees of it (what
bench/goal_coverage.py counts for an episode's goals). Prints the share of poses covered by no frame
and by fewer than 10, the median cover, and with --box the same per box (world metres, tried in
order; the rest is "other") with the box's frames. With --facing, each box's poses are split as
failures_by_goal_box.py splits goals: "across" within 45 degrees of the box's short side's direction (in a
corridor, facing a wall), "along" otherwise. Reads ground-truth poses: analysis side only.
"""
import argparse

import numpy as np
from collected_data import one_environment
from goal_boxes import add_box_arguments, box_of, faces_across, parse_boxes
from goal_coverage import HEADING_DEG, RADIUS_M
from map_grid import read_grid
from scipy.ndimage import distance_transform_edt, label
from scipy.spatial import cKDTree

STEP_M, HEADINGS = 0.25, 12

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("data")
parser.add_argument("map", help="the map: its YAML, or a built-in map's name")
add_box_arguments(parser)
args = parser.parse_args()
boxes = parse_boxes(args.box)

with one_environment(args.data) as env:
    poses, agent_radius = env["gt/pose"][:], float(env.attrs["agent_radius_m"])
image, res, origin = read_grid(args.map)
clearance = distance_transform_edt(image > 205) * res  # metres to the nearest occupied or unknown cell (trinary)
# Only the places the data can reach: the navigable components that hold a frame (not closed rooms
# or a scan's outside).
components, _ = label(clearance >= agent_radius)
frame_rows = np.clip(image.shape[0] - 1 - np.floor((poses[:, 1] - origin[1]) / res).astype(int), 0, image.shape[0] - 1)
frame_cols = np.clip(np.floor((poses[:, 0] - origin[0]) / res).astype(int), 0, image.shape[1] - 1)
reached = np.isin(components, np.setdiff1d(np.unique(components[frame_rows, frame_cols]), [0]))
stride = max(1, int(round(STEP_M / res)))
rows, cols = np.nonzero(reached[::stride, ::stride])
rows, cols = rows * stride, cols * stride
xy = np.stack([origin[0] + (cols + 0.5) * res, origin[1] + (image.shape[0] - 1 - rows + 0.5) * res], axis=1)

tree = cKDTree(poses[:, :2])
headings = np.arange(HEADINGS) * 2 * np.pi / HEADINGS - np.pi
cover = np.zeros((len(xy), HEADINGS), dtype=int)
for i, near in enumerate(tree.query_ball_point(xy, RADIUS_M)):
    theta = poses[near, 2]
    off = np.abs((theta[None, :] - headings[:, None] + np.pi) % (2 * np.pi) - np.pi)
    cover[i] = (off < np.radians(HEADING_DEG)).sum(axis=1)


def line(label, c, frames=None):
    extra = "" if frames is None else f", {frames} frames"
    return (f"{label}: {c.size} poses, none {np.mean(c == 0):.3f}, fewer than 10 {np.mean(c < 10):.3f}, "
            f"median {np.median(c):.0f}{extra}")


print(f"{args.data}: {len(poses)} frames; {len(xy)} places x {HEADINGS} headings on {args.map}")
print(line("all", cover))
if boxes:
    pose_box = np.array([box_of(boxes, x, y) for x, y in xy])
    frame_box = np.array([box_of(boxes, x, y) for x, y in poses[:, :2]])
    for box in boxes + [("other",)]:
        name = box[0]
        m = pose_box == name
        if not m.any():
            continue
        print(line(name, cover[m], int((frame_box == name).sum())))
        if args.facing and name != "other":
            across = faces_across(box, headings)
            print(line(f"  {name} across", cover[m][:, across]))
            print(line(f"  {name} along", cover[m][:, ~across]))
