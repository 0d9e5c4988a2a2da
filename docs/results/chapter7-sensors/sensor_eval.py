#!/usr/bin/python3
"""A virtual sensor's raw output on every image of a dataset split, in numpy (float32, as
src/gp/languages.cc evaluates the image-classifier language: protected division a / 0 = 1,
PIXEL and EDGE1 indices rounded and clamped to the strip, EDGE1 = pixel(x + 1) - pixel(x) with
the last pixel repeated, MAX/MIN of the strip, IMAX/IMIN the first index of the extreme; grey
levels times the sensor's intensity_scale). Used by the chapter 7 scripts that need per-image
outcomes, which no evoball command writes; `check` compares a trained sensor's test score with
the one its report.json gives, to show that this evaluator and evoball's agree.

usage: sensor_eval.py check SENSOR.yaml DATASET     # SENSOR.report.json beside SENSOR.yaml
"""
import csv
import json
import os
import re
import sys

import numpy as np
import yaml
from scipy import stats


def Parse(text):
    tokens = re.findall(r"\(|\)|[^\s()]+", text)
    pos = 0

    def Node():
        nonlocal pos
        t = tokens[pos]
        pos += 1
        if t != "(":
            return t
        head = tokens[pos]
        pos += 1
        args = []
        while tokens[pos] != ")":
            args.append(Node())
        pos += 1
        return [head] + args
    return Node()


def Evaluate(tree, images):
    """Raw outputs (float32, one per image) of a parsed tree on (N, P) float32 intensities."""
    n, pixels = images.shape
    rows = np.arange(n)
    edge1 = np.concatenate([images[:, 1:], images[:, -1:]], axis=1) - images

    def Index(x):
        x = np.where(np.isnan(x), np.float32(0), x)
        x = np.clip(x, np.float32(0), np.float32(pixels - 1))
        return (x + np.float32(0.5)).astype(np.int64)

    def Eval(node):
        if isinstance(node, str):
            if node == "MAX":
                return images.max(axis=1)
            if node == "MIN":
                return images.min(axis=1)
            if node == "IMAX":
                return images.argmax(axis=1).astype(np.float32)
            if node == "IMIN":
                return images.argmin(axis=1).astype(np.float32)
            if node.startswith("p") and node[1:].isdigit():
                return images[:, min(int(node[1:]), pixels - 1)]
            return np.full(n, np.float32(float(node)), dtype=np.float32)
        head, args = node[0], [Eval(a) for a in node[1:]]
        if head == "+":
            return args[0] + args[1]
        if head == "-":
            return args[0] - args[1]
        if head == "*":
            return args[0] * args[1]
        if head == "%":
            b = args[1]
            return np.where(b == 0, np.float32(1), args[0] / np.where(b == 0, np.float32(1), b))
        if head == "IFLTE":
            return np.where(args[0] <= args[1], args[2], args[3])
        if head == "PIXEL":
            return images[rows, Index(args[0])]
        if head == "EDGE1":
            return edge1[rows, Index(args[0])]
        raise ValueError(f"unknown function {head}")

    with np.errstate(all="ignore"):
        return Eval(tree).astype(np.float32)


def Load(sensor_path):
    with open(sensor_path) as f:
        return yaml.safe_load(f)


def Split(dataset, split, pixels):
    """(labels of the split's images, their (N, P) grey levels as uint8)."""
    with open(os.path.join(dataset, "labels.csv")) as f:
        labels = list(csv.DictReader(f))
    with open(os.path.join(dataset, "splits", split + ".txt")) as f:
        index = [int(line) for line in f if line.strip()]
    grey = np.fromfile(os.path.join(dataset, f"images_{pixels}.u8"), dtype=np.uint8)
    return [labels[i] for i in index], grey.reshape(-1, pixels)[index]


def Raw(sensor, grey):
    intensities = (grey.astype(np.float64) * sensor["intensity_scale"]).astype(np.float32)
    return Evaluate(Parse(sensor["tree"]), intensities)


def Score(sensor, labels, raw):
    """Proportion correct (detectors) or |rank correlation| on ball images without a goal."""
    kind = sensor["sensor"]
    if kind == "ball_position":
        keep = [i for i, r in enumerate(labels)
                if r["ball_present"] == "1" and r["goal_present"] == "0"]
        pos = [float(labels[i]["ball_position"]) for i in keep]
        return abs(stats.spearmanr(raw[keep].astype(np.float64), pos).statistic)
    truth = np.array([r["ball_present" if kind == "ball_detector" else "goal_present"] == "1"
                      for r in labels])
    return float(np.mean((raw > 0) == truth))


def main():
    if len(sys.argv) != 4 or sys.argv[1] != "check":
        sys.exit(__doc__)
    sensor = Load(sys.argv[2])
    labels, grey = Split(sys.argv[3], "test", sensor["language"]["pixels"])
    score = Score(sensor, labels, Raw(sensor, grey))
    report = sys.argv[2][:-len(".yaml")] + ".report.json"
    with open(report) as f:
        expected = json.load(f)["report_splits"]["test"]["score"]
    print(f"{sys.argv[2]}: this evaluator {score:.10f}, evoball {expected:.10f}: "
          f"{'same' if abs(score - expected) < 1e-9 else 'DIFFERENT'}")
    return 0 if abs(score - expected) < 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
