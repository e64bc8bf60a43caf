"""Writes the validation split of the orchard photos as a folder `dronebee detect` can score:
OUT/images/ (symbolic links to the crops of the validation source photos, never copies) and
OUT/val.json (their COCO boxes), the split recomputed from the seed as train.py makes it.

    /usr/bin/python3 training/ffd/validation_folder.py --out /tmp/val
    build/dronebee detect --images /tmp/val/images --coco /tmp/val/val.json --model ffd --out /tmp/pred.json
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from data import source_photo, split_sources  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--real", default=os.path.join(ROOT, "..", "shared", "data", "applebbch81_dev"))
    p.add_argument("--seed", type=int, default=1, help="train.py's --seed")
    p.add_argument("--val-fraction", type=float, default=0.2, help="train.py's --val-fraction")
    args = p.parse_args()
    real = os.path.abspath(args.real)
    gt = json.load(open(os.path.join(real, "instances.json")))
    _, val = split_sources(gt, args.val_fraction, args.seed)
    keep = set(val)
    images = [im for im in gt["images"] if source_photo(im["file_name"]) in keep]
    ids = {im["id"] for im in images}
    os.makedirs(os.path.join(args.out, "images"), exist_ok=True)
    for im in images:
        link = os.path.join(args.out, "images", im["file_name"])
        if not os.path.lexists(link):
            os.symlink(os.path.join(real, "images", im["file_name"]), link)
    subset = {"images": images, "annotations": [a for a in gt["annotations"] if a["image_id"] in ids],
              "categories": gt["categories"]}
    json.dump(subset, open(os.path.join(args.out, "val.json"), "w"))
    print(f"{len(images)} crops of {len(val)} validation photos, {len(subset['annotations'])} apples, in {args.out}")


if __name__ == "__main__":
    main()
