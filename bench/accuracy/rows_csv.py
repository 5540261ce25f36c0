#!/usr/bin/env python3
"""Table II figures from the out-of-fold rows that `affmap train --rows-csv FILE` writes.

  rows_csv.py average A.csv[:WEIGHT] B.csv[:WEIGHT] ...
      per label, precision and recall at 0.5 of the weighted mean log-odds of the files' p_
      columns (each clamped to [1e-7, 1 - 1e-7]); every file must hold the same rows in the
      same order. One file gives its own Table II to two decimals.
  rows_csv.py pieces A.csv
      where the errors lie: rows of one view that share the object-level features
      object_log_segments, footprint_long and footprint_short are taken as one object
      hypothesis; counts the segments outside their true object's largest hypothesis and their
      label errors, and the Table II of the mean log-odds over each true object's segments of a
      view (an oracle of the grouping) and over each hypothesis.
  rows_csv.py pooled A.csv QUANTILE WEIGHT
      each push label's log-odds z of a row pulled down towards a low quantile q of its
      hypothesis' (the rows sharing the features above): (1 - WEIGHT) z + WEIGHT min(q, z), with
      q the hypothesis' log-odds at rank QUANTILE x (rows - 1) from the least, rounded down
      (0 = the least, 0.5 = the lower median); QUANTILE and WEIGHT in [0, 1]. Lift and grasp
      unchanged. Prints the Table II before and after.
  rows_csv.py shifted A.csv OFFSET
      OFFSET added to every push label's log-odds (a constant shift of their threshold); prints
      the Table II before and after.
  rows_csv.py rules A.csv
      how often the four push rules (the rule_ columns) agree with the labels over the
      (segment, direction) pairs of the segments of neither floor nor wall role.
  rows_csv.py hits A.csv SCENES
      per class of movable object (from the scene.json files under the folder SCENES) and bucket
      of foreign_log_hits_<dir> (0, 1-4, 5-19, 20 or more cells), over (segment, direction)
      pairs: how often the push is blocked by the labels, and the wrong answers of the p_
      columns on each side.
  rows_csv.py unseen A.csv
      per push direction and fifth of prism_unseen_<dir> (the share of the cells the object's
      prism sweeps into that lie behind what the sensor saw, or where it saw nothing), over the
      (segment, direction) pairs of the segments of neither floor nor wall role: how often the
      labels let the push through, and the pushes the p_ columns allow that the labels block.
  rows_csv.py blockers A.csv BLOCKERS.csv
      the (segment, direction) pairs the p_ columns allow and the labels block, by the class of
      the pushed object and the classes of what blocks it (BLOCKERS.csv: the output of `affmap
      blockers --scenes` on the same scenes), the ten (object, direction) pairs holding most, and
      per 0.02 m band of contact_m (the travel at which the push first meets a blocker) how many
      blocked pairs the p_ columns allow.

Standard library only (csv, json, math, os).
"""
import collections
import csv
import json
import math
import os
import sys

LABELS = ["pushable_forward", "pushable_backward", "pushable_left", "pushable_right",
          "liftable", "graspable"]
HYPOTHESIS_COLUMNS = ["object_log_segments", "footprint_long", "footprint_short"]
PUSH_DIRECTIONS = {"pushable_forward": "front", "pushable_backward": "back",
                   "pushable_left": "left", "pushable_right": "right"}


def logit(p):
    p = min(max(p, 1e-7), 1 - 1e-7)
    return math.log(p / (1 - p))


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def row_key(row):
    return (row["scene"], row["view"], row["segment"])


def table2(rows, log_odds_of):
    """Per-label (precision, recall) in % with log_odds_of(row_index, label) > 0 as positive."""
    figures = []
    for label in LABELS:
        tp = fp = fn = 0
        for i, row in enumerate(rows):
            truth = row["truth_" + label] == "1"
            predicted = log_odds_of(i, label) > 0
            tp += predicted and truth
            fp += predicted and not truth
            fn += truth and not predicted
        figures.append((100.0 * tp / max(tp + fp, 1), 100.0 * tp / max(tp + fn, 1)))
    return figures


def print_table2(figures):
    for label, (p, r) in zip(LABELS, figures):
        print(f"{label:20s} {p:6.2f} {r:6.2f}")
    mean_p = sum(p for p, _ in figures) / len(figures)
    mean_r = sum(r for _, r in figures) / len(figures)
    print(f"{'average':20s} {mean_p:6.2f} {mean_r:6.2f}")


def average(arguments):
    paths, weights = [], []
    for argument in arguments:
        path, _, weight = argument.partition(":")
        paths.append(path)
        weights.append(float(weight) if weight else 1.0)
    tables = [read_rows(path) for path in paths]
    keys = [row_key(row) for row in tables[0]]
    for path, rows in zip(paths, tables):
        if [row_key(row) for row in rows] != keys:
            sys.exit(f"{path}: not the rows of {paths[0]} in the same order")
    total = sum(weights)

    def mean_log_odds(i, label):
        return sum(w * logit(float(t[i]["p_" + label])) for w, t in zip(weights, tables)) / total

    print_table2(table2(tables[0], mean_log_odds))


def log_odds_of_rows(rows):
    """Per row, each label's log-odds from its p_ column."""
    return [{label: logit(float(row["p_" + label])) for label in LABELS} for row in rows]


def indices_by_group(rows, group_of_row):
    """The row indices of each group, group_of_row(row) naming a row's group."""
    members = collections.defaultdict(list)
    for i, row in enumerate(rows):
        members[group_of_row(row)].append(i)
    return members.values()


def print_before_after(rows, before, title, after):
    """Table II of before(i, label), then under title of after(i, label)."""
    print("before:")
    print_table2(table2(rows, before))
    print(f"{title}:")
    print_table2(table2(rows, after))


def mean_over_groups(rows, group_of_row):
    """Each row's log-odds per label replaced by the mean over the rows of its group."""
    z = log_odds_of_rows(rows)
    means = [dict() for _ in rows]
    for indices in indices_by_group(rows, group_of_row):
        for label in LABELS:
            m = sum(z[i][label] for i in indices) / len(indices)
            for i in indices:
                means[i][label] = m
    return lambda i, label: means[i][label]


def hypothesis(row):
    """The object hypothesis of a row: its view and the hypothesis-level features it shares."""
    return (row["scene"], row["view"]) + tuple(row[c] for c in HYPOTHESIS_COLUMNS)


def pooled(path, quantile, weight):
    if not (0 <= quantile <= 1 and 0 <= weight <= 1):
        sys.exit(f"pooled: QUANTILE {quantile} and WEIGHT {weight} must both lie in [0, 1]")
    rows = read_rows(path)
    z = log_odds_of_rows(rows)
    pulled = [dict(values) for values in z]
    for indices in indices_by_group(rows, hypothesis):
        for label in PUSH_DIRECTIONS:
            ordered = sorted(z[i][label] for i in indices)
            low = ordered[int(quantile * (len(ordered) - 1))]
            for i in indices:
                pulled[i][label] = (1 - weight) * z[i][label] + weight * min(low, z[i][label])
    print_before_after(rows, lambda i, label: z[i][label],
                       f"pooled (quantile {quantile}, weight {weight})",
                       lambda i, label: pulled[i][label])


def shifted(path, offset):
    rows = read_rows(path)
    z = log_odds_of_rows(rows)
    moved = lambda i, label: z[i][label] + (offset if label in PUSH_DIRECTIONS else 0.0)
    print_before_after(rows, lambda i, label: z[i][label], f"push log-odds shifted by {offset}",
                       moved)


def movable_rows(path):
    """The rows of the CSV at path whose segment has neither the floor's nor a wall's role."""
    return [row for row in read_rows(path) if row["role_floor"] != "1" and row["role_wall"] != "1"]


def rules(path):
    agree = pairs = 0
    for row in movable_rows(path):
        for label in PUSH_DIRECTIONS:
            pairs += 1
            agree += row["rule_" + label] == row["truth_" + label]
    print(f"the push rules agree with the labels on {agree} of {pairs} pairs "
          f"({100.0 * agree / max(pairs, 1):.1f} %)")


def object_classes(scenes_dir):
    """(scene folder name, object id) -> class, from every scene.json under scenes_dir."""
    classes = {}
    for scene in sorted(os.listdir(scenes_dir)):
        path = os.path.join(scenes_dir, scene, "scene.json")
        if os.path.exists(path):
            with open(path) as f:
                for obj in json.load(f)["objects"]:
                    classes[(scene, str(obj["id"]))] = obj["class"]
    return classes


HIT_BUCKETS = ["0", "1-4", "5-19", "20+"]


def hit_bucket(cells):
    """The HIT_BUCKETS entry of a count of cells."""
    return HIT_BUCKETS[0 if cells < 0.5 else 1 if cells < 4.5 else 2 if cells < 19.5 else 3]


def hits(path, scenes_dir):
    classes = object_classes(scenes_dir)
    # (class, bucket) -> [blocked, blocked but predicted free, free, free but predicted blocked]
    counts = collections.defaultdict(lambda: [0, 0, 0, 0])
    rows = read_rows(path)
    unknown = 0
    for row in rows:
        object_class = classes.get((row["scene"], row["object"]))
        if object_class is None:
            unknown += 1
            continue
        if object_class in ("floor", "wall"):
            continue
        for label, direction in PUSH_DIRECTIONS.items():
            bucket = hit_bucket(math.expm1(float(row["foreign_log_hits_" + direction])))
            free = row["truth_" + label] == "1"
            predicted_free = float(row["p_" + label]) > 0.5
            entry = counts[(object_class, bucket)]
            entry[2 if free else 0] += 1
            entry[3 if free else 1] += free != predicted_free
    if unknown == len(rows):
        sys.exit(f"hits: no row's (scene, object) is in a scene.json under {scenes_dir}")
    if unknown:
        print(f"{unknown} of {len(rows)} rows left out: their object is in no scene.json there")
    print(f"{'class':8s} {'hits':5s} {'pairs':>6s} {'blocked':>8s} {'free wrong':>13s} "
          f"{'blocked wrong':>15s}")
    order = lambda item: (item[0][0], HIT_BUCKETS.index(item[0][1]))
    for (object_class, bucket), (blocked, blocked_wrong, free, free_wrong) in sorted(
            counts.items(), key=order):
        print(f"{object_class:8s} {bucket:5s} {blocked + free:6d} {blocked / (blocked + free):8.2f} "
              f"{free_wrong:5d} of {free:5d} {blocked_wrong:6d} of {blocked:5d}")


def unseen(path):
    # (direction, fifth) -> [pairs, free by the labels, allowed but blocked]
    counts = collections.defaultdict(lambda: [0, 0, 0])
    for row in movable_rows(path):
        for label, direction in PUSH_DIRECTIONS.items():
            fifth = min(4, int(round(5 * float(row["prism_unseen_" + direction]), 6)))
            free = row["truth_" + label] == "1"
            entry = counts[(direction, fifth)]
            entry[0] += 1
            entry[1] += free
            entry[2] += not free and float(row["p_" + label]) > 0.5
    print(f"{'direction':9s} {'unseen':>8s} {'pairs':>6s} {'free':>5s} {'allowed, blocked':>17s}")
    for (direction, fifth), (pairs, free, wrong) in sorted(counts.items()):
        print(f"{direction:9s} {fifth / 5:4.1f}-{(fifth + 1) / 5:3.1f} {pairs:6d} "
              f"{free / pairs:5.2f} {wrong:17d}")


def blockers(path, blockers_path):
    with open(blockers_path, newline="") as f:
        reader = csv.DictReader(f)
        why = {(row["scene"], row["object"], row["label"]): row for row in reader}
        has_contact = "contact_m" in (reader.fieldnames or [])
    by_classes, by_push = collections.Counter(), collections.Counter()
    by_contact = collections.defaultdict(collections.Counter)  # bucket -> blocked, allowed
    wrong = unexplained = 0
    for row in read_rows(path):
        for label in PUSH_DIRECTIONS:
            if row["truth_" + label] == "1":
                continue
            entry = why.get((row["scene"], row["object"], label))
            allowed = float(row["p_" + label]) > 0.5
            if has_contact and entry is not None and entry["contact_m"]:
                bucket = contact_bucket(float(entry["contact_m"]))
                by_contact[bucket]["blocked"] += 1
                by_contact[bucket]["allowed"] += allowed
            if not allowed:
                continue
            wrong += 1
            if entry is None:  # a static object, or one BLOCKERS.csv does not list
                unexplained += 1
                continue
            blocker_classes = sorted({b.split(":")[0] for b in entry["blockers"].split("+")})
            by_classes[entry["class"] + " <- " + "+".join(blocker_classes)] += 1
            by_push[(row["scene"], row["object"], entry["class"], label, entry["blockers"])] += 1
    if wrong and unexplained == wrong:
        sys.exit(f"blockers: no wrongly allowed pair's (scene, object) is in {blockers_path}")
    print(f"{wrong} pairs allowed and blocked; {unexplained} of them on objects "
          f"{os.path.basename(blockers_path)} does not list (floor, walls)")
    for classes, count in by_classes.most_common():
        print(f"{count:6d}  {classes}")
    print("the ten (object, direction) pairs holding most:")
    for (scene, obj, object_class, label, who), count in by_push.most_common(10):
        print(f"{count:6d}  {scene} {object_class} {obj} {label}: {who}")
    if not has_contact:
        print(f"{os.path.basename(blockers_path)} has no contact_m column (an older affmap)")
        return
    print("blocked pairs by the travel at which the push first meets a blocker (contact_m):")
    for bucket in sorted(by_contact):
        counts = by_contact[bucket]
        print(f"  {bucket}: {counts['blocked']:6d} blocked, {counts['allowed']:6d} allowed "
              f"({counts['allowed'] / counts['blocked']:.2f})")


def contact_bucket(contact_m):
    """The 0.02 m band of a contact travel (a multiple of 0.01 m): "0.01-0.02 m", "0.03-0.04 m"..."""
    low = 0.01 + 0.02 * (max(0, round(contact_m * 100) - 1) // 2)
    return f"{low:.2f}-{low + 0.01:.2f} m"


def pieces(path):
    rows = read_rows(path)
    true_object = lambda row: (row["scene"], row["view"], row["object"])
    spread = collections.defaultdict(collections.Counter)
    for row in rows:
        spread[true_object(row)][hypothesis(row)] += 1
    largest = {obj: counts.most_common(1)[0][0] for obj, counts in spread.items()}
    split = sum(1 for counts in spread.values() if len(counts) > 1)
    errors = collections.Counter()
    count = collections.Counter()
    for row in rows:
        place = "outside" if hypothesis(row) != largest[true_object(row)] else "inside"
        count[place] += 1
        errors[place] += sum((float(row["p_" + l]) > 0.5) != (row["truth_" + l] == "1")
                             for l in LABELS)
    all_errors = errors["inside"] + errors["outside"]
    print(f"{len(spread)} object views, {split} split over two or more hypotheses")
    print(f"{count['outside']} of {len(rows)} segments outside their object's largest hypothesis, "
          f"with {errors['outside']} of {all_errors} label errors "
          f"({errors['outside'] / max(count['outside'], 1):.2f} per segment against "
          f"{errors['inside'] / max(count['inside'], 1):.2f})")
    print("mean log-odds over each true object of a view (oracle):")
    print_table2(table2(rows, mean_over_groups(rows, true_object)))
    print("mean log-odds over each hypothesis:")
    print_table2(table2(rows, mean_over_groups(rows, hypothesis)))


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "average":
        average(sys.argv[2:])
    elif len(sys.argv) == 3 and sys.argv[1] == "pieces":
        pieces(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "pooled":
        pooled(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]))
    elif len(sys.argv) == 4 and sys.argv[1] == "shifted":
        shifted(sys.argv[2], float(sys.argv[3]))
    elif len(sys.argv) == 3 and sys.argv[1] == "rules":
        rules(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "hits":
        hits(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "blockers":
        blockers(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "unseen":
        unseen(sys.argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
