"""Trains FFD from scratch on this machine's CPU: seeded, resumable, with a progress line and a
loss/AP log (JSON lines) to plot.

    /usr/bin/python3 training/ffd/train.py --out runs/ffd            # or scripts/train_detector.sh

The schedule is split in stages (--stage-iters); a stage ends with a checkpoint and a validation on
the held-out source photos, and a run started again with the same --out goes on from the last
checkpoint (checkpoints are also written every --checkpoint-every iterations).
"""
import argparse
import glob
import json
import math
import os
import sys
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from boxes import xyxy_to_xywh  # noqa: E402
from coco_eval import evaluate  # noqa: E402
from data import CANVAS, ApplePatches, RealPhotos, SampleMixer, SimFrames, preprocess, split_sources  # noqa: E402
import losses as losses_module  # noqa: E402
from losses import ffd_loss  # noqa: E402
from model import FFD, STRIDE, query_centres  # noqa: E402

MIX = {"real": 0.45, "real_paste": 0.15, "sim": 0.2, "sim_paste": 0.2}


def parse_args():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.abspath(os.path.join(here, "..", ".."))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True, help="run folder: checkpoints, log.jsonl, split.json")
    p.add_argument("--real", default=os.path.join(root, "..", "shared", "data", "applebbch81_dev"),
                   help="the applebbch81_dev folder (images/, instances.json)")
    p.add_argument("--sim", default="", help="glob of simulator recordings (folders with mav0/rgbd0)")
    p.add_argument("--iters", type=int, default=4000, help="total iterations")
    p.add_argument("--stage-iters", type=int, default=500, help="iterations per stage (checkpoint + validation)")
    p.add_argument("--checkpoint-every", type=int, default=100)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--weight-decay", type=float, default=5e-4)
    p.add_argument("--warmup", type=int, default=300)
    p.add_argument("--threads", type=int, default=1,
                   help="intra-op threads; 1 is fastest on a shared 2-core machine (OpenMP threads stall when preempted)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--val-fraction", type=float, default=0.2, help="share of source photos held out")
    p.add_argument("--ablate", choices=["none", "one_to_many", "centre_prior"], default="none",
                   help="train without a part of the loss (the model card's ablation): the one-to-many branch or the centre prior")
    p.add_argument("--stop-after", type=int, default=0,
                   help="stop (with a checkpoint) at this iteration, the schedule still that of --iters; 0: run to the end")
    p.add_argument("--max-minutes", type=float, default=0, help="stop (with a checkpoint) after this long; 0: no limit")
    return p.parse_args()


def lr_at(it, args):
    if it < args.warmup:
        return args.lr * (it + 1) / args.warmup
    t = (it - args.warmup) / max(1, args.iters - args.warmup)
    return args.lr * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(1.0, t))))


@torch.no_grad()
def predict(model, rgb, input_size=320, max_dets=100):
    """COCO-style boxes [x, y, w, h] in the image's own pixels and scores, best first."""
    x, scale = preprocess(rgb, input_size)
    scores, boxes = model(torch.from_numpy(x)[None])
    scores, boxes = scores[0].numpy(), boxes[0].numpy() / scale
    order = np.argsort(-scores, kind="stable")[:max_dets]
    h, w = rgb.shape[:2]
    b = boxes[order]
    b[:, [0, 2]] = b[:, [0, 2]].clip(0, w)
    b[:, [1, 3]] = b[:, [1, 3]].clip(0, h)
    return xyxy_to_xywh(b), scores[order]


def validate(model, photos):
    model.eval()
    gt, dt = {}, {}
    for i, (img, boxes) in enumerate(zip(photos.images, photos.boxes)):
        xywh = xyxy_to_xywh(boxes)
        gt[i] = {"boxes": xywh, "area": xywh[:, 2] * xywh[:, 3], "crowd": np.zeros(len(xywh), bool)}
        b, s = predict(model, img)
        dt[i] = {"boxes": b, "scores": s}
    model.train()
    return evaluate(gt, dt)


class Batches(torch.utils.data.IterableDataset):
    """The batches of iterations first..last-1, drawn in a worker process so that drawing the next
    batch overlaps the network's work on this one; each sample's generator is seeded by
    (seed, iteration, slot), so the stream does not depend on the worker or on resuming."""

    def __init__(self, mixer, seed, first, last, batch):
        self.mixer, self.seed, self.first, self.last, self.batch = mixer, seed, first, last, batch

    def __iter__(self):
        import cv2
        cv2.setNumThreads(1)
        torch.set_num_threads(1)
        for it in range(self.first, self.last):
            imgs, targets = [], []
            for slot in range(self.batch):
                img, boxes = self.mixer.sample(np.random.default_rng([self.seed, it, slot]))
                imgs.append(torch.from_numpy(img.astype(np.float32) / 255.0).permute(2, 0, 1))
                targets.append(torch.from_numpy(boxes))
            yield torch.stack(imgs).contiguous(memory_format=torch.channels_last), targets


def save(path, model, opt, it, best):
    tmp = path + ".tmp"
    torch.save({"model": model.state_dict(), "opt": opt.state_dict(), "iter": it, "best": best}, tmp)
    os.replace(tmp, path)


def main():
    args = parse_args()
    torch.set_num_threads(args.threads)
    if args.ablate == "one_to_many":
        losses_module.AUX_WEIGHT = 0.0
    elif args.ablate == "centre_prior":
        losses_module.OUTSIDE = 0.0
        losses_module.CENTRE_PRIOR = False
    torch.manual_seed(args.seed)
    os.makedirs(args.out, exist_ok=True)
    gt = json.load(open(os.path.join(args.real, "instances.json")))
    train_src, val_src = split_sources(gt, args.val_fraction, args.seed)
    json.dump({"seed": args.seed, "train": train_src, "validation": val_src}, open(os.path.join(args.out, "split.json"), "w"), indent=1)
    real = RealPhotos(args.real, train_src)
    val = RealPhotos(args.real, val_src)
    sim = SimFrames(sorted(glob.glob(args.sim))) if args.sim else SimFrames([])
    patches = ApplePatches(real)
    mixer = SampleMixer(real, sim, patches, MIX)
    print(f"data: {len(real)} training crops of {len(train_src)} photos, {len(val)} validation crops of {len(val_src)} photos, "
          f"{len(sim)} simulator frames, {len(patches)} apple patches", flush=True)

    # channels-last is about 1.5x faster for these convolutions on the CPU (oneDNN)
    model = FFD().to(memory_format=torch.channels_last)
    opt = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=args.weight_decay)
    last = os.path.join(args.out, "last.pt")
    it, best = 0, -1.0
    if os.path.exists(last):
        ck = torch.load(last)
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["opt"])
        it, best = ck["iter"], ck["best"]
        print(f"resumed at iteration {it}", flush=True)
    log = open(os.path.join(args.out, "log.jsonl"), "a")
    centres = query_centres(CANVAS, CANVAS)
    model.train()
    start, t_iter = time.time(), []
    loader = torch.utils.data.DataLoader(Batches(mixer, args.seed, it, args.iters, args.batch), batch_size=None,
                                         num_workers=1, prefetch_factor=2)
    batches = iter(loader)
    while it < args.iters:
        t0 = time.time()
        for g in opt.param_groups:
            g["lr"] = lr_at(it, args)
        batch, targets = next(batches)
        logits, boxes, aux = model.training_outputs(batch)
        losses = ffd_loss(logits, boxes, aux, targets, centres, float(STRIDE), float(CANVAS))
        opt.zero_grad()
        losses["total"].backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
        opt.step()
        it += 1
        t_iter.append(time.time() - t0)
        if it % 20 == 0:
            rec = {"iter": it, "lr": lr_at(it - 1, args), "s_per_iter": float(np.median(t_iter[-20:]))}
            rec.update({k: round(float(v), 4) for k, v in losses.items()})
            log.write(json.dumps(rec) + "\n")
            log.flush()
            eta = (args.iters - it) * rec["s_per_iter"] / 60
            sys.stdout.write(f"\rtrain: {it}/{args.iters} ({100 * it // args.iters} %) loss {rec['total']:.3f} "
                             f"cls {rec['cls']:.3f} giou {rec['o2o_giou']:.3f} {rec['s_per_iter']:.2f} s/it, ETA {eta:.0f} min ")
            sys.stdout.flush()
        stage_end = it % args.stage_iters == 0 or it == args.iters
        out_of_time = (args.max_minutes > 0 and (time.time() - start) / 60 >= args.max_minutes) or it == args.stop_after
        if it % args.checkpoint_every == 0 or stage_end or out_of_time:
            save(last, model, opt, it, best)
        if stage_end:
            t = time.time()
            ap = validate(model, val)
            improved = ap["AP"] > best
            if improved:
                best = ap["AP"]
                torch.save(model.state_dict(), os.path.join(args.out, "best.pt"))
            save(last, model, opt, it, best)
            log.write(json.dumps({"iter": it, "validation": ap, "best": improved}) + "\n")
            log.flush()
            print(f"\nstage {it // args.stage_iters}: validation AP {ap['AP']:.1f} AP50 {ap['AP50']:.1f} AP75 {ap['AP75']:.1f} "
                  f"AP_S {ap['AP_S']:.1f} AP_M {ap['AP_M']:.1f} AP_L {ap['AP_L']:.1f} ({time.time() - t:.0f} s)", flush=True)
        if out_of_time:
            print(f"\nstopped at iteration {it}; run again (without --stop-after) to go on", flush=True)
            return
    print(f"\ndone: {it} iterations, best validation AP {best:.1f}", flush=True)


if __name__ == "__main__":
    main()
