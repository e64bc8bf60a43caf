#!/usr/bin/env python3
"""Writes a random COCO case (ground truth + results) for cross-checking the C++ box AP against
../shared/tools/coco_ap.py. Not run by the tests: random_gt.json / random_pred.json here were made
with it and their expected figures (in tests/experiments/test_coco_evaluation.cpp) come from coco_ap.py.

usage: make_random_case.py SEED GT.json PRED.json [--images N]
Two categories, boxes of every size range (some exactly on its bounds), an `area` a little under
w * h on some boxes (as from a mask), jittered, duplicated and background detections, scores
rounded to 3 decimals (ties), an image with more than 100 detections of one category, images with no
ground truth and images with no detections. No crowd boxes: coco_ap.py does not handle them.
"""
import argparse
import json
import random


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("seed", type=int)
    ap.add_argument("gt")
    ap.add_argument("pred")
    ap.add_argument("--images", type=int, default=12)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    images, anns, preds = [], [], []
    for i in range(1, a.images + 1):
        images.append({"id": i, "file_name": f"img_{i:03d}.png", "width": 640, "height": 480})
        n_gt = 0 if i % 7 == 3 else rng.randint(1, 12)
        for _ in range(n_gt):
            side = rng.choice([rng.uniform(4, 31), rng.uniform(33, 95), rng.uniform(97, 220), 32.0, 96.0])
            w, h = side * rng.uniform(0.7, 1.3), side * rng.uniform(0.7, 1.3)
            if rng.random() < 0.2:
                w, h = side, side  # area exactly on a range bound
            x, y = rng.uniform(0, 640 - w), rng.uniform(0, 480 - h)
            area = w * h * (rng.uniform(0.75, 1.0) if rng.random() < 0.3 else 1.0)
            cat = 1 if rng.random() < 0.7 else 2
            anns.append({"id": len(anns) + 1, "image_id": i, "category_id": cat, "bbox": [x, y, w, h],
                         "area": area, "iscrowd": 0})
            if i % 5 == 4:
                continue  # an image where nothing is found
            for _ in range(rng.choice([0, 1, 1, 1, 2, 3])):  # misses, hits, duplicates
                s = rng.uniform(0.0, 0.25) * max(w, h)
                preds.append({"image_id": i, "category_id": cat if rng.random() < 0.9 else 3 - cat,
                              "bbox": [x + rng.gauss(0, s * 0.3), y + rng.gauss(0, s * 0.3),
                                       max(1.0, w + rng.gauss(0, s)), max(1.0, h + rng.gauss(0, s))],
                              "score": round(rng.random(), 3)})
        n_bg = 130 if i == 2 else rng.randint(0, 6)  # image 2: past the 100-detection cut
        for _ in range(n_bg):
            w = rng.uniform(5, 150)
            h = w * rng.uniform(0.6, 1.5)
            preds.append({"image_id": i, "category_id": 1 if i == 2 else rng.choice([1, 2]),
                          "bbox": [rng.uniform(0, 600), rng.uniform(0, 440), w, h], "score": round(rng.random() * 0.8, 3)})
    rng.shuffle(preds)
    gt = {"images": images, "annotations": anns, "categories": [{"id": 1, "name": "apple"}, {"id": 2, "name": "pear"}]}
    with open(a.gt, "w") as f:
        json.dump(gt, f)
    with open(a.pred, "w") as f:
        json.dump(preds, f)


if __name__ == "__main__":
    main()
