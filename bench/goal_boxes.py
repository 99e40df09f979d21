"""Named boxes of a map that bench scripts group goals and poses by, the way a goal faces in its box,
and what kind of failure an episode is. Imported by failures_by_goal_box.py, dataset_coverage.py and
failures_by_bin.py (run them from anywhere: Python puts bench/ on the path)."""
import numpy as np

FAILURE_KINDS = ["STOP < 2 m", "STOP >= 2 m", "passed", "lost"]


def add_box_arguments(parser, required=False):
    parser.add_argument("--box", nargs=5, action="append", required=required, default=None if required else [],
                        metavar=("NAME", "X0", "X1", "Y0", "Y1"), help="a box in world metres (repeatable)")
    parser.add_argument("--facing", action="store_true",
                        help="split each box's goals or poses into those facing across it and along it")


def parse_boxes(box_args):
    return [(b[0], *map(float, b[1:])) for b in box_args]


def box_of(boxes, x, y):
    """The name of the first box holding (x, y); "other" when none does."""
    for name, x0, x1, y0, y1 in boxes:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return name
    return "other"


def faces_across(box, theta):
    """Whether heading theta (radians; a float or an array) is within 45 degrees of the box's short side's
    direction: in a corridor, facing one of its walls."""
    _, x0, x1, y0, y1 = box
    crossed_along_y = (x1 - x0) >= (y1 - y0)  # a box long in x is crossed along y
    facing_y = np.abs(np.sin(theta)) > np.sin(np.radians(45))
    return facing_y == crossed_along_y


def failure_kind(episode):
    """One of FAILURE_KINDS for a failed episode of an `o4a navigate eval` log: a STOP short of the goal, a
    STOP at a look-alike, the goal passed within 1 m without a STOP, or lost (never within 1 m)."""
    if episode["status"] == "reached":
        return "STOP < 2 m" if episode["dtg"] < 2 else "STOP >= 2 m"
    return "passed" if episode["ssr"] > 0 else "lost"


def kind_counts(failed_episodes):
    kinds = [failure_kind(e) for e in failed_episodes]
    return ", ".join(f"{k} {kinds.count(k)}" for k in FAILURE_KINDS)
