#!/usr/bin/python3
"""How well an `o4a collect` dataset covers the poses navigation goals take, from its ground-truth poses and
the map. A pose's cover is the dataset's frames within 0.5 m and 30 degrees of it: the views h has seen of
that place, looking that way (what `o4a navigate eval --data` writes per goal as goal_coverage).

Subcommands (each has --help):
  poses DATA MAP [--box ...] [--facing]   every 0.25 m of the reachable space x 12 headings: the share of
                                          poses covered by no frame and by fewer than 10, the median cover
  goals DATA MAP LOG...                   the goals of episode logs by cover and by clearance from the walls,
                                          with the share of goals and one method's SR in each band
  drift DATA                              dead reckoning of the recorded actions against the ground truth: its
                                          median and 90th-percentile error over 1, 2, 4 ... 128 actions

MAP is a map_server YAML or a built-in map's name. Reads ground-truth poses: analysis side only.
"""

import numpy as np
from common import (add_box_arguments, box_of, faces_across, one_environment, parse_boxes, read_episodes, read_grid,
                    subcommand_parser)

RADIUS_M, HEADING_DEG = 0.5, 30.0
STEP_M, HEADINGS = 0.25, 12


def poses(args):
    from scipy.ndimage import distance_transform_edt, label
    from scipy.spatial import cKDTree

    bx = parse_boxes(args.box)
    with one_environment(args.data) as env:
        frames, agent_radius = env["gt/pose"][:], float(env.attrs["agent_radius_m"])
    image, res, origin = read_grid(args.map)
    clearance = distance_transform_edt(image > 205) * res  # metres to the nearest occupied or unknown cell
    # Only the places the data can reach: the navigable components that hold a frame (not closed rooms or a
    # scan's outside).
    components, _ = label(clearance >= agent_radius)
    frame_rows = np.clip(image.shape[0] - 1 - np.floor((frames[:, 1] - origin[1]) / res).astype(int), 0,
                         image.shape[0] - 1)
    frame_cols = np.clip(np.floor((frames[:, 0] - origin[0]) / res).astype(int), 0, image.shape[1] - 1)
    reached = np.isin(components, np.setdiff1d(np.unique(components[frame_rows, frame_cols]), [0]))
    stride = max(1, int(round(STEP_M / res)))
    rows, cols = np.nonzero(reached[::stride, ::stride])
    rows, cols = rows * stride, cols * stride
    xy = np.stack([origin[0] + (cols + 0.5) * res, origin[1] + (image.shape[0] - 1 - rows + 0.5) * res], axis=1)

    tree = cKDTree(frames[:, :2])
    headings = np.arange(HEADINGS) * 2 * np.pi / HEADINGS - np.pi
    cover = np.zeros((len(xy), HEADINGS), dtype=int)
    for i, near in enumerate(tree.query_ball_point(xy, RADIUS_M)):
        theta = frames[near, 2]
        off = np.abs((theta[None, :] - headings[:, None] + np.pi) % (2 * np.pi) - np.pi)
        cover[i] = (off < np.radians(HEADING_DEG)).sum(axis=1)

    def line(name, c, count=None):
        extra = "" if count is None else f", {count} frames"
        return (f"{name}: {c.size} poses, none {np.mean(c == 0):.3f}, fewer than 10 {np.mean(c < 10):.3f}, "
                f"median {np.median(c):.0f}{extra}")

    print(f"{args.data}: {len(frames)} frames; {len(xy)} places x {HEADINGS} headings on {args.map}")
    print(line("all", cover))
    if bx:
        pose_box = np.array([box_of(bx, x, y) for x, y in xy])
        frame_box = np.array([box_of(bx, x, y) for x, y in frames[:, :2]])
        for box in bx + [("other",)]:
            name = box[0]
            m = pose_box == name
            if not m.any():
                continue
            print(line(name, cover[m], int((frame_box == name).sum())))
            if args.facing and name != "other":
                across = faces_across(box, headings)
                print(line(f"  {name} across", cover[m][:, across]))
                print(line(f"  {name} along", cover[m][:, ~across]))


def goals(args):
    with one_environment(args.data) as env:
        frames = env["gt/pose"][:]
    image, res, origin = read_grid(args.map)
    wall_rows, wall_cols = np.nonzero(image < 100)
    walls = np.stack([origin[0] + (wall_cols + 0.5) * res, origin[1] + (image.shape[0] - 1 - wall_rows + 0.5) * res],
                     axis=1)
    episodes = read_episodes(args.logs, args.method, only_bin=args.bin)
    counts, clearance, success, very_hard = [], [], [], []
    for e in episodes:
        gx, gy, gt = e["goal"]
        near = np.hypot(frames[:, 0] - gx, frames[:, 1] - gy) < RADIUS_M
        facing = np.abs((frames[:, 2] - gt + np.pi) % (2 * np.pi) - np.pi) < np.radians(HEADING_DEG)
        counts.append(int((near & facing).sum()))
        clearance.append(float(np.sqrt(((walls - [gx, gy]) ** 2).sum(axis=1).min())))
        success.append(e["success"])
        very_hard.append(e["bin"] == "very_hard")
    counts, clearance, success, very_hard = map(np.array, (counts, clearance, success, very_hard))
    print(f"{args.data}: {len(frames)} frames; {len(episodes)} {args.method} goals from {', '.join(args.logs)}")
    print(f"frames within {RADIUS_M} m and {HEADING_DEG:.0f} deg of a goal: median {np.median(counts):.0f}, "
          f"goals with none {np.mean(counts == 0):.3f}, with fewer than 10 {np.mean(counts < 10):.3f}")

    def row(name, m):
        vh = m & very_hard
        sr = f"{success[m].mean():.2f}" if m.any() else "-"
        vh_sr = f"{success[vh].mean():.2f}" if vh.any() else "-"
        print(f"| {name} | {m.mean():.3f} | {sr} | {vh.sum()} | {vh_sr} |")

    print("\n| goal coverage (frames) | share of goals | SR | very hard goals | very hard SR |\n|---|---:|---:|---:|---:|")
    for lo, hi in [(0, 0), (1, 3), (4, 9), (10, 19), (20, None)]:
        row(f"{lo}" if lo == hi else f"{lo}+" if hi is None else f"{lo}-{hi}",
            (counts >= lo) & (counts <= (hi if hi is not None else counts.max())))
    print("\n| goal clearance (m) | share of goals | SR | very hard goals | very hard SR |\n|---|---:|---:|---:|---:|")
    for lo, hi in [(0, 0.3), (0.3, 0.5), (0.5, 1.0), (1.0, np.inf)]:
        row(f"{lo}-{hi}", (clearance >= lo) & (clearance < hi))


def drift(args):
    with one_environment(args.data) as env:
        actions, truth = env["action"][:], env["gt/pose"][:]
        starts, lengths = env["traj_start"][:], env["traj_length"][:]
    turn = np.radians(args.turn_deg)

    def relative(p, q):  # q in p's frame
        dx, dy = q[:, 0] - p[:, 0], q[:, 1] - p[:, 1]
        c, s = np.cos(p[:, 2]), np.sin(p[:, 2])
        return np.stack([c * dx + s * dy, -s * dx + c * dy, np.angle(np.exp(1j * (q[:, 2] - p[:, 2])))], 1)

    errors = {n: [] for n in (1, 2, 4, 8, 16, 32, 64, 128)}
    for start, length in zip(starts, lengths):
        a = actions[start:start + length - 1]
        theta = np.concatenate([[0.0], np.cumsum(np.where(a == 2, turn, np.where(a == 3, -turn, 0.0)))])
        step = np.where(a == 1, args.step_m, 0.0)
        x = np.concatenate([[0.0], np.cumsum(step * np.cos(theta[:-1]))])
        y = np.concatenate([[0.0], np.cumsum(step * np.sin(theta[:-1]))])
        reckoned, real = np.stack([x, y, theta], 1), truth[start:start + length]
        for n in errors:
            if length > n:
                d = relative(reckoned[:-n], reckoned[n:]) - relative(real[:-n], real[n:])
                errors[n].append(np.stack([np.hypot(d[:, 0], d[:, 1]),
                                           np.degrees(np.abs(np.angle(np.exp(1j * d[:, 2]))))], 1))
    print("actions  position median / p90 (m)  heading median / p90 (deg)")
    for n, e in errors.items():
        if e:
            e = np.concatenate(e)
            print(f"{n:7d}  {np.median(e[:, 0]):.3f} / {np.percentile(e[:, 0], 90):.3f}"
                  f"              {np.median(e[:, 1]):.1f} / {np.percentile(e[:, 1], 90):.1f}")


def main():
    parser, sub = subcommand_parser(__doc__)

    p = sub.add_parser("poses", help="how evenly the dataset covers the poses a goal can take",
                       description="Poses are every 0.25 m of the navigable space the data reaches (clearance of at "
                       "least the dataset's agent radius; the components that hold a frame) facing 12 headings. Prints "
                       "the share of poses covered by no frame and by fewer than 10, the median cover, and with --box the "
                       "same per box with the box's frames; with --facing each box's poses split into 'across' (within "
                       "45 degrees of the box's short side: in a corridor, facing a wall) and 'along'.")
    p.add_argument("data", help="DATA.h5 of one map")
    p.add_argument("map", help="the map: its YAML, or a built-in map's name")
    add_box_arguments(p)
    p.set_defaults(run=poses)

    p = sub.add_parser("goals", help="episode goals by cover and clearance, with a method's SR",
                       description="For every episode's goal, the dataset frames within 0.5 m and 30 degrees and the "
                       "goal's clearance from the walls; by cover and by clearance, the share of goals and the SR the log "
                       "records (overall and in the very hard bin). The SR means something only for a log of a bundle "
                       "trained on DATA; the cover columns hold for any log of the same episodes.")
    p.add_argument("data", help="DATA.h5 of one map")
    p.add_argument("map", help="the map: its YAML, or a built-in map's name")
    p.add_argument("logs", nargs="+", metavar="LOG", help="episodes.jsonl (several are pooled)")
    p.add_argument("--method", default="o4a")
    p.add_argument("--bin", choices=("easy", "medium", "hard", "very_hard"), help="one bin only (default: all)")
    p.set_defaults(run=goals)

    p = sub.add_parser("drift", help="how far dead reckoning of the actions drifts from the ground truth",
                       description="Integrates each trajectory's recorded actions (FORWARD, LEFT, RIGHT of the given "
                       "step sizes) and compares the motion over every span of n actions with the ground-truth poses': "
                       "zero in an exact world, growing with n under actuation noise (docs/LEARNING.md).")
    p.add_argument("data", help="DATA.h5 of one map")
    p.add_argument("--step-m", type=float, default=0.25)
    p.add_argument("--turn-deg", type=float, default=15.0)
    p.set_defaults(run=drift)

    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    main()
