"""theory_oracle.py - the theory bank's answers and known mistakes, worked out again in Python from each
variant's facts (the proof in grader/quiz/theory.c's --theory-proof lines), independently of the C oracle.

work_out(kind, facts) returns (answer, {mistake label: the value that mistake gives}).
"""
import math

WALL_SIZE = 64
TEXTURE_SIZE = 64
VIEWPLANE_LENGTH = 640
KIT_DISTANCE = (VIEWPLANE_LENGTH / 2) / math.tan(math.pi / 6)  # (VIEWPLANE_LENGTH / 2) / tan(FOV / 2), FOV 60


def unit(radians):
    return math.cos(radians), math.sin(radians)


def normalize(v):
    length = math.hypot(*v)
    return (v[0] / length, v[1] / length)


def ray_direction(player, right, distance, n, normalized=True):
    v = (distance * player[0] - (VIEWPLANE_LENGTH // 2 - n) * right[0],
         distance * player[1] - (VIEWPLANE_LENGTH // 2 - n) * right[1])
    return normalize(v) if normalized else v


def across(coordinate, direction):
    """From a coordinate to the first grid line a ray going `direction` meets."""
    before = math.floor(coordinate / WALL_SIZE) * WALL_SIZE
    return before - coordinate if direction < 0 else before + WALL_SIZE - coordinate


def viewplane_distance(f):
    fov, length = float(f["fov_degrees"]), float(f["length"])
    half = length / 2
    return half / math.tan(math.radians(fov) / 2), {
        "degrees-for-radians": half / math.tan(fov / 2),
        "full-field-of-view": half / math.tan(math.radians(fov)),
        "whole-viewplane": length / math.tan(math.radians(fov) / 2),
        "sin-for-tan": half / math.sin(math.radians(fov) / 2)}


def ray_component(f):
    angle, n, distance = float(f["angle_degrees"]), int(f["n"]), float(f["distance"])
    pick = 1 if f["component"] == "y" else 0
    player = unit(math.radians(angle))
    right = (-player[1], player[0])
    wrong = unit(angle)
    wrong_right = (-wrong[1], wrong[0])
    return ray_direction(player, right, distance, n)[pick], {
        "mirrored": ray_direction(player, right, distance, VIEWPLANE_LENGTH - n)[pick],
        "degrees-for-radians": ray_direction(wrong, wrong_right, distance, n)[pick],
        "swapped-roles": ray_direction(right, player, distance, n)[pick],
        "not-normalized": ray_direction(player, right, distance, n, normalized=False)[pick]}


def first_crossing(f):
    start = (float(f["x"]), float(f["y"]))
    angle = float(f["angle_degrees"])
    axis = 0 if f["lines"] == "vertical" else 1
    ray, wrong = unit(math.radians(angle)), unit(angle)
    # Along the ray to a line a distance S across: |S / ray's component across the lines|.
    def length(r, a, behind=False):
        s = across(start[a], -r[a] if behind else r[a])
        return abs(s / r[a])
    return length(ray, axis), {
        "wrong-grid-line": length(ray, axis, behind=True),
        "degrees-for-radians": length(wrong, axis),
        "other-kind-of-line": length(ray, 1 - axis)}


def step_component(f):
    angle = float(f["angle_degrees"])
    vertical = f["step"] == "vertical"
    def component(r):
        # The reciprocal projection of one cell across onto the ray: the ray scaled by WALL_SIZE / |its across part|.
        return WALL_SIZE * (r[1] / abs(r[0]) if vertical else r[0] / abs(r[1]))
    ray = unit(math.radians(angle))
    answer = component(ray)
    projected = WALL_SIZE * abs(ray[0]) * ray[1] if vertical else WALL_SIZE * abs(ray[1]) * ray[0]
    return answer, {"degrees-for-radians": component(unit(angle)), "projection-not-reciprocal": projected,
                    "mirrored-sign": -answer}


def wall_height(f):
    facing, offset, length = float(f["facing_degrees"]), float(f["offset_degrees"]), float(f["length"])
    corrected = f["corrected"] == "1"
    along = abs(length * math.cos(math.radians(offset)))
    height = lambda distance: WALL_SIZE * KIT_DISTANCE / distance
    used = along if corrected else length
    mistakes = {"no-viewplane-distance": WALL_SIZE / used, "divided-by-cosine": height(length * length / along)}
    mistakes["fisheye-not-corrected" if corrected else "corrected-anyway"] = height(length if corrected else along)
    return height(used), mistakes


def texture_column(f):
    start = (float(f["start_x"]), float(f["start_y"]))
    hit = (float(f["hit_x"]), float(f["hit_y"]))
    vertical = f["type"] == "VERTICAL"
    ray = (hit[0] - start[0], hit[1] - start[1])
    flipped = ray[0] < 0 if vertical else ray[1] > 0
    def column(point, axis, flip):
        offset = point[axis] - math.floor(point[axis] / WALL_SIZE) * WALL_SIZE
        c = math.floor(offset * TEXTURE_SIZE / WALL_SIZE)
        return TEXTURE_SIZE - 1 - c if flip else c
    axis = 1 if vertical else 0
    return column(hit, axis, flipped), {"flip-wrong": column(hit, axis, not flipped),
                                        "wrong-axis": column(hit, 1 - axis, flipped),
                                        "ray-without-start": column(ray, axis, flipped)}


KINDS = {"viewplane-distance": viewplane_distance, "ray-direction": ray_component,
         "first-crossing": first_crossing, "step-vector": step_component, "wall-height": wall_height,
         "texture-column": texture_column}


def work_out(kind, facts):
    return KINDS[kind](facts)


def float_slack(kind, answer):
    """How far a correct float solution may land from the answer: a few float roundings of a value this size
    (a texture column: the grader's one column either way)."""
    return 1.0 if kind == "texture-column" else 1e-5 * abs(answer) + 1e-4
