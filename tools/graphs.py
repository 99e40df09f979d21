#!/usr/bin/python3
"""A learned graph.h5 (`o4a graph build`) against the ground truth of its dataset, beyond what
`o4a audit graph` reports: where the false edges are, which trajectory registrations are wrong, how right the
closures are by the action f† names; and how much of one graph another holds.

Subcommands (each has --help):
  false-edges GRAPH DATA       non-chain edges joining frames > 0.75 m apart: lengths, the pairs of 1 m cells
                               and of trajectories holding most of them (look-alike places show up here)
  registrations GRAPH DATA     trajectory pairs the graph closes between, and which are wrong
                               (--unchecked G0: which registrations a check dropped, wrong or true)
  closures GRAPH DATA          loop-closure precision by f†'s action, and how far off the wrong ones are
  compare EXHAUSTIVE RADIUS    the share of one graph's edges another holds (the radius mode's recall)
  without-false-edges GRAPH DATA OUT
                               GRAPH without its false edges, by ground truth: what p+ trained on it would gain
                               (`o4a train geodesic --graph OUT`), a diagnostic, never a recipe

DATA is the graph's dataset (one map). Reads ground-truth poses: analysis side only, never part of learning.
"""
import collections

import numpy as np
from common import (NEAR_MISS_M, TRUE_DEG, TRUE_M, check_nodes, fail, one_environment, read_graph,
                    subcommand_parser)


def trajectory_ids(env):
    return np.repeat(np.arange(len(env["traj_start"])), env["traj_length"][:])


def piece_ids(env, span):
    """Each frame's piece when the trajectories are cut into pieces of `span` actions (span + 1 frames), as
    `train.dead_reckoning_span` cuts them."""
    ids, first = [], 0
    for length in env["traj_length"][:]:
        ids.append(first + np.arange(length) // (span + 1))
        first = ids[-1][-1] + 1 if length else first
    return np.concatenate(ids)


def edge_lengths(graph_path, edges, poses, data_path):
    """The distance between each edge's two frames by the dataset's poses (metres)."""
    check_nodes(graph_path, edges, data_path, len(poses))
    return np.linalg.norm(poses[edges[:, 0], :2] - poses[edges[:, 1], :2], axis=1)


def false_edges(args):
    with one_environment(args.data) as env:
        poses, trajectory = env["gt/pose"][:], trajectory_ids(env)
        piece = piece_ids(env, args.span) if args.span else None
    edges, chain, _ = read_graph(args.graph, "edges", "chain")
    chain = chain.astype(bool)
    i, j = edges[:, 0], edges[:, 1]
    length = edge_lengths(args.graph, edges, poses, args.data)
    false = ~chain & (length > NEAR_MISS_M)
    print(f"{(~chain).sum()} non-chain edges, {false.sum()} false (> {NEAR_MISS_M} m apart)")
    if not false.any():
        return
    q = np.percentile(length[false], [0, 25, 50, 75, 100])
    print("false edges' length (m): min {:.2f}, quartiles {:.2f} / {:.2f} / {:.2f}, max {:.2f}".format(*q))
    cells = collections.Counter()
    for a, b in zip(np.floor(poses[i[false], :2]).astype(int), np.floor(poses[j[false], :2]).astype(int)):
        cells[tuple(sorted((tuple(a), tuple(b))))] += 1
    print(f"most joined pairs of 1 m cells (x, y of the lower-left corner), of {len(cells)}:")
    for (a, b), n in cells.most_common(args.top):
        print(f"  ({a[0]:3d}, {a[1]:3d}) - ({b[0]:3d}, {b[1]:3d}): {n} edge(s), "
              f"{np.hypot(a[0] - b[0], a[1] - b[1]):.1f} m apart")
    pair = np.sort(np.stack([trajectory[i], trajectory[j]], axis=1), axis=1)
    true = ~chain & (length <= TRUE_M)
    print(f"{(trajectory[i[false]] == trajectory[j[false]]).sum()} false edge(s) within one trajectory; "
          "pairs of trajectories holding the most:")
    for (a, b), n in collections.Counter(map(tuple, pair[false])).most_common(args.top):
        same = (pair[:, 0] == a) & (pair[:, 1] == b)
        print(f"  trajectories {a} and {b}: {n} false, {int((same & true).sum())} true closure(s) between them")
    if piece is not None:
        false_by_pieces(piece, i[~chain], j[~chain], false[~chain], args.span)


def false_by_pieces(piece, i, j, false, span):
    """How the false closures spread over the pairs of pieces they join: a few pairs of pieces registered wrongly
    hold most of them when nearly all of those pairs' closures are false."""
    a, b = np.minimum(piece[i], piece[j]), np.maximum(piece[i], piece[j])
    pairs, of = np.unique(np.stack([a, b], axis=1), axis=0, return_inverse=True)
    of = of.ravel()
    share = np.bincount(of, weights=false) / np.bincount(of)
    bad = share >= 0.5
    print(f"pairs of pieces of {span} actions holding closures: {len(pairs)}; {bad.sum()} of them mostly false "
          f"(half or more) hold {int(false[bad[of]].sum())} of the {int(false.sum())} false closures")
    good = share < 0.5
    mostly_true = np.bincount(pairs[good].ravel(), minlength=piece.max() + 1)
    if bad.any():
        print(f"the pieces of those pairs have a median of {np.median(mostly_true[pairs[bad].ravel()]):.0f} mostly "
              "true pairs besides")


def registrations(args):
    with one_environment(args.data) as env:
        poses, trajectory = env["gt/pose"][:], trajectory_ids(env)

    def of(path):
        """(A, B) -> (closures, wrong) for every pair of trajectories the graph closes between."""
        edges, chain, _ = read_graph(path, "edges", "chain")
        chain = chain.astype(bool)
        check_nodes(path, edges, args.data, len(poses))
        i, j = edges[~chain, 0], edges[~chain, 1]
        across = trajectory[i] != trajectory[j]
        i, j = i[across], j[across]
        distance = np.linalg.norm(poses[i, :2] - poses[j, :2], axis=1)
        by_pair = collections.defaultdict(list)
        for a, b, d in zip(np.minimum(trajectory[i], trajectory[j]), np.maximum(trajectory[i], trajectory[j]), distance):
            by_pair[(a, b)].append(d)
        return {p: (len(d), np.median(d) > NEAR_MISS_M) for p, d in by_pair.items()}

    kept = of(args.graph)
    wrong = [p for p, (_, w) in kept.items() if w]
    print(f"{args.graph}: {len(kept)} registrations, {len(wrong)} wrong, holding "
          f"{sum(kept[p][0] for p in wrong)} closures")
    for p in sorted(wrong, key=lambda p: -kept[p][0])[:10]:
        print(f"  trajectories {p[0]} and {p[1]}: {kept[p][0]} closures")
    if args.unchecked:
        unchecked = of(args.unchecked)
        dropped = [p for p in unchecked if p not in kept]
        dropped_wrong = sum(unchecked[p][1] for p in dropped)
        print(f"against {args.unchecked} ({len(unchecked)} registrations, "
              f"{sum(w for _, w in unchecked.values())} wrong): {len(dropped)} dropped, {dropped_wrong} wrong and "
              f"{len(dropped) - dropped_wrong} true")


def closures(args):
    with one_environment(args.data) as env:
        poses = env["gt/pose"][:]
    edges, actions, chain, _ = read_graph(args.graph, "edges", "action", "chain")
    chain = chain.astype(bool)
    check_nodes(args.graph, edges, args.data, len(poses))
    edges, actions = edges[~chain], actions[~chain]
    source, target = poses[edges[:, 0]], poses[edges[:, 1]]
    distance = np.hypot(*(target[:, :2] - source[:, :2]).T)
    turn = np.degrees(np.abs((target[:, 2] - source[:, 2] + np.pi) % (2 * np.pi) - np.pi))
    right = (distance <= TRUE_M) & (turn <= TRUE_DEG)
    print(f"{len(edges)} closures, precision {right.mean() if len(edges) else float('nan'):.3f}")
    print("| f† action | closures | precision | median distance of the wrong ones (m) | median turn (°) |")
    print("|---|---:|---:|---:|---:|")
    for a, name in enumerate(["STOP", "FORWARD", "LEFT", "RIGHT"]):
        m = actions == a
        if m.any():
            wrong = m & ~right
            print(f"| {name} | {m.sum()} | {right[m].mean():.3f} | "
                  f"{np.median(distance[wrong]) if wrong.any() else 0:.2f} | "
                  f"{np.median(turn[wrong]) if wrong.any() else 0:.1f} |")


def compare(args):
    def edge_set(path):
        edges, attrs = read_graph(path, "edges")
        if "num_nodes" not in attrs:
            fail(f"{path}: no num_nodes attribute (not an o4a graph.h5)")
        n = int(attrs["num_nodes"])
        e = edges.astype(np.int64)
        return n, set((e[:, 0] * n + e[:, 1]).tolist())

    (n_full, full), (n_fast, fast) = edge_set(args.exhaustive), edge_set(args.radius)
    if n_full != n_fast:
        fail(f"{args.exhaustive} has {n_full} nodes, {args.radius} {n_fast}: not graphs of the same frames")
    print(f"exhaustive edges {len(full)}, radius edges {len(fast)}, recall {len(full & fast) / max(1, len(full)):.4f}")


def without_false_edges(args):
    import h5py
    with one_environment(args.data) as env:
        poses = env["gt/pose"][:]
    edges, chain, action, weight, attrs = read_graph(args.graph, "edges", "chain", "action", "weight")
    keep = (chain != 0) | (edge_lengths(args.graph, edges, poses, args.data) <= NEAR_MISS_M)
    with h5py.File(args.out, "w") as out:
        for k, v in attrs.items():
            out.attrs[k] = v
        for name, values in (("edges", edges), ("chain", chain), ("action", action), ("weight", weight)):
            out.create_dataset(name, data=values[keep])
    print(f"{args.out}: {keep.sum()} of {len(keep)} edges kept, {(~keep).sum()} non-chain edges over "
          f"{NEAR_MISS_M} m left out")


def main():
    parser, sub = subcommand_parser(__doc__)

    p = sub.add_parser("false-edges", help="where the graph's false edges (> 0.75 m) are",
                       description="The non-chain edges whose frames are more than 0.75 m apart by the poses: their "
                       "lengths, the pairs of 1 m cells they join most often, and the pairs of trajectories holding most "
                       "of them with the true closures (<= 0.30 m) between the same two. Wormholes between look-alike "
                       "places show up as one pair of cells holding many edges; a pair of trajectories registered on "
                       "false closures alone as a pair with none true.")
    p.add_argument("graph", help="graph.h5")
    p.add_argument("data", help="its dataset, DATA.h5")
    p.add_argument("--top", type=int, default=10, help="how many pairs to list (default 10)")
    p.add_argument("--span", type=int, default=0,
                   help="also by pairs of pieces of this many actions (the bundle's train.dead_reckoning_span)")
    p.set_defaults(run=false_edges)

    p = sub.add_parser("registrations", help="which trajectory registrations are wrong",
                       description="A pair of trajectories counts as registered when the graph holds closures between "
                       "them (the graph keeps only the closures its registration agrees with), and as wrong when the "
                       "median distance between those closures' frames is over 0.75 m. With --unchecked, the "
                       "registrations that graph has and this one does not are the ones a check dropped.")
    p.add_argument("graph", help="graph.h5")
    p.add_argument("data", help="its dataset, DATA.h5")
    p.add_argument("--unchecked", metavar="GRAPH0", help="the same graph built without the check "
                   "(`o4a graph build ... --set graph.cycle_check=false`)")
    p.set_defaults(run=registrations)

    p = sub.add_parser("closures", help="loop-closure precision by the action f† names",
                       description="The share of closures (the edges but the chain) whose frames are truly one action "
                       "apart (<= 0.30 m and <= 17 degrees: the audit's 0.25 m / 15 degrees with its default tolerance), "
                       "by f†'s action, and the median distance and turn of the wrong ones.")
    p.add_argument("graph", help="graph.h5")
    p.add_argument("data", help="its dataset, DATA.h5")
    p.set_defaults(run=closures)

    p = sub.add_parser("compare", help="the share of one graph's edges another holds",
                       description="The fraction of EXHAUSTIVE's directed edges that RADIUS also has: the recall of "
                       "`o4a graph build --candidates radius` against `--candidates exhaustive` on the same frames.")
    p.add_argument("exhaustive", help="graph.h5 of --candidates exhaustive")
    p.add_argument("radius", help="graph.h5 of --candidates radius")
    p.set_defaults(run=compare)

    p = sub.add_parser("without-false-edges", help="the graph without its false edges (> 0.75 m), by ground truth",
                       description="Writes OUT: GRAPH's chain edges and the non-chain edges whose frames are at most "
                       "0.75 m apart by the poses, with GRAPH's attributes. p+ trained on it (`o4a train geodesic "
                       "--graph OUT`) shows what the false edges cost navigation. Uses ground truth: a diagnostic only.")
    p.add_argument("graph", help="graph.h5")
    p.add_argument("data", help="its dataset, DATA.h5")
    p.add_argument("out", help="the graph.h5 to write")
    p.set_defaults(run=without_false_edges)

    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    main()
