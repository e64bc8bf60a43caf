"""Where FFD's time goes, on one core: the network's multiply-accumulates and the median time of
its parts (backbone, Latent Object Representation, Query Transformation, heads), each part frozen
and optimised as the C++ detector runs the whole (torch.jit.optimize_for_inference), on a 320x240
frame padded to 320x256. The C++ benchmark (bench_ffd) times the detector itself, end to end,
against the colour detector on the same frames.

    /usr/bin/python3 bench/perception/ffd_profile.py [--model perception/models/ffd_apple.pt] [--repeats 200]
"""
import argparse
import os
import sys
import time

import numpy as np
import torch

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "training", "ffd"))
from model import FFD, multiply_accumulates  # noqa: E402


class Heads(torch.nn.Module):
    """FFD.decode (a method, not a module) as a module of its own, to time the heads alone."""

    def __init__(self, model: FFD):
        super().__init__()
        self.model = model

    def forward(self, q: torch.Tensor):
        return self.model.decode(q)


def median_ms(fn, x, repeats):
    with torch.no_grad():
        for _ in range(5):
            fn(*x)
        ts = []
        for _ in range(repeats):
            t = time.perf_counter()
            fn(*x)
            ts.append(time.perf_counter() - t)
    return 1000 * float(np.median(ts)), 1000 * float(np.percentile(ts, 95))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--weights", default="", help="a training state dict (best.pt); default: untrained weights (same time)")
    p.add_argument("--repeats", type=int, default=200)
    args = p.parse_args()
    torch.set_num_threads(1)
    model = FFD().eval()
    if args.weights:
        state = torch.load(args.weights)
        model.load_state_dict(state["model"] if "model" in state else state)
    h, w = 256, 320
    macs = multiply_accumulates(model, h, w)
    total_macs = sum(v for k, v in macs if k != "aux_cls_head")
    print(f"multiply-accumulates at {w}x{h} (inference, aux head excluded): {total_macs / 1e6:.0f} M")
    for k, v in macs:
        if k != "aux_cls_head":
            print(f"  {k:16s} {v / 1e6:7.1f} M  ({100 * v / total_macs:.1f} %)")
    opt = lambda m: torch.jit.optimize_for_inference(torch.jit.freeze(torch.jit.script(m.eval())))
    whole, whole95 = median_ms(opt(model), (torch.rand(1, 3, h, w),), args.repeats)
    q = torch.rand(1, 128, h // 16, w // 16)
    # the parts as the model holds them (the backbone without the input normalisation, a few
    # element-wise operations)
    inputs = {"backbone": (model.backbone, (torch.rand(1, 3, h, w),)),
              "lor": (model.lor, (torch.rand(1, 128, h // 16, w // 16), torch.rand(1, 256, h // 32, w // 32))),
              "query_transform": (model.query_transform, (q,)), "heads": (Heads(model), (q,))}
    print(f"whole network: median {whole:.2f} ms, p95 {whole95:.2f} ms per frame (one thread)")
    parts = {}
    for name, (part, x) in inputs.items():
        parts[name], _ = median_ms(opt(part), x, args.repeats)
    s = sum(parts.values())
    for name, t in parts.items():
        print(f"  {name:16s} {t:6.2f} ms  ({100 * t / s:.0f} % of the parts' sum {s:.2f} ms)")


if __name__ == "__main__":
    main()
