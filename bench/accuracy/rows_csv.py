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

Standard library only (csv, math).
"""
import collections
import csv
import math
import sys

LABELS = ["pushable_forward", "pushable_backward", "pushable_left", "pushable_right",
          "liftable", "graspable"]
HYPOTHESIS_COLUMNS = ["object_log_segments", "footprint_long", "footprint_short"]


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


def mean_over_groups(rows, group_of_row):
    """Each row's log-odds per label replaced by the mean over the rows of its group."""
    members = collections.defaultdict(list)
    for i, row in enumerate(rows):
        members[group_of_row(row)].append(i)
    means = [dict() for _ in rows]
    for indices in members.values():
        for label in LABELS:
            m = sum(logit(float(rows[i]["p_" + label])) for i in indices) / len(indices)
            for i in indices:
                means[i][label] = m
    return lambda i, label: means[i][label]


def pieces(path):
    rows = read_rows(path)
    hypothesis = lambda row: (row["scene"], row["view"]) + tuple(row[c] for c in HYPOTHESIS_COLUMNS)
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
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
