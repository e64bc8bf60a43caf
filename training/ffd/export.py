"""Exports a trained FFD for the C++ detector (perception/ffd_detector.cpp) and checks the round trip.

    /usr/bin/python3 training/ffd/export.py --weights runs/ffd/best.pt --frame FRAME.png

writes perception/models/ffd_apple.pt (frozen TorchScript), perception/models/ffd_apple.json (the
sidecar: input size, padding, threshold) and, from a simulator-rendered frame, the C++ test's
fixture tests/data/ffd/{sim_frame.png, expected_detections.json}. Before writing, it loads the
TorchScript file back and checks that its outputs equal the eager model's (round trip).
"""
import argparse
import json
import os
import shutil
import sys

import cv2
import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from data import PAD_VALUE, preprocess  # noqa: E402
from model import BACKBONE_STRIDE, FFD  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
INPUT_SIZE = 320
THRESHOLD = 0.5  # on simulator frames: precision 0.94 at 0.5 against 0.57 at 0.3, and no false map instance


def detections(scores, boxes, scale, width, height, threshold):
    """As perception/ffd_detector.cpp turns outputs into services::FruitDetection (inclusive px)."""
    out = []
    for i in np.argsort(-scores, kind="stable"):
        if scores[i] < threshold or len(out) >= 100:
            break
        x1, y1, x2, y2 = (boxes[i] / scale).tolist()
        x1, x2 = min(max(x1, 0.0), width), min(max(x2, 0.0), width)
        y1, y2 = min(max(y1, 0.0), height), min(max(y2, 0.0), height)
        xmin, ymin = min(int(np.floor(x1)), width - 1), min(int(np.floor(y1)), height - 1)
        xmax, ymax = max(int(np.ceil(x2)) - 1, xmin), max(int(np.ceil(y2)) - 1, ymin)
        out.append({"bbox": [xmin, ymin, xmax, ymax], "score": round(float(scores[i]), 6)})
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", required=True, help="a state dict (best.pt) or a checkpoint (last.pt)")
    p.add_argument("--frame", required=True, help="a simulator colour frame (PNG) for the C++ test fixture")
    p.add_argument("--out", default=os.path.join(ROOT, "perception", "models", "ffd_apple.pt"))
    p.add_argument("--fixture", default=os.path.join(ROOT, "tests", "data", "ffd"))
    args = p.parse_args()
    torch.set_num_threads(1)
    state = torch.load(args.weights)
    model = FFD()
    model.load_state_dict(state["model"] if "model" in state else state)
    model.eval()
    scripted = torch.jit.freeze(torch.jit.script(model))
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    tmp = args.out + ".tmp"
    scripted.save(tmp)

    rgb = cv2.cvtColor(cv2.imread(args.frame, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    x, scale = preprocess(rgb, INPUT_SIZE)
    with torch.no_grad():
        s_eager, b_eager = model(torch.from_numpy(x)[None])
        loaded = torch.jit.load(tmp)
        s_ts, b_ts = loaded(torch.from_numpy(x)[None])
        s_opt, b_opt = torch.jit.optimize_for_inference(torch.jit.load(tmp))(torch.from_numpy(x)[None])
    for name, s, b in (("TorchScript", s_ts, b_ts), ("optimised TorchScript", s_opt, b_opt)):
        ds, db = float((s - s_eager).abs().max()), float((b - b_eager).abs().max())
        print(f"round trip, {name} vs eager: max |score diff| {ds:.2e}, max |box diff| {db:.2e} px")
        if ds > 1e-4 or db > 1e-2:
            os.remove(tmp)
            sys.exit(f"export: {name} differs from the eager model")
    os.replace(tmp, args.out)
    sidecar = {"format": "dronebee-ffd-1", "input_size": INPUT_SIZE, "multiple": BACKBONE_STRIDE,
               "pad_value": PAD_VALUE, "score_threshold": THRESHOLD}
    json.dump(sidecar, open(os.path.splitext(args.out)[0] + ".json", "w"), indent=1)

    os.makedirs(args.fixture, exist_ok=True)
    shutil.copyfile(args.frame, os.path.join(args.fixture, "sim_frame.png"))
    dets = detections(s_eager[0].numpy(), b_eager[0].numpy(), scale, rgb.shape[1], rgb.shape[0], THRESHOLD)
    json.dump({"image": "sim_frame.png", "input_size": INPUT_SIZE, "threshold": THRESHOLD, "detections": dets},
              open(os.path.join(args.fixture, "expected_detections.json"), "w"), indent=1)
    print(f"wrote {args.out}, its sidecar, and the fixture ({len(dets)} detections) in {args.fixture}")


if __name__ == "__main__":
    main()
