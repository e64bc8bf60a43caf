"""COCO box AP for one category, as pycocotools computes it (Debian has no pycocotools).

IoU thresholds .50:.05:.95, 101 recall points, at most 100 detections per image (best first),
greedy matching by descending score, crowd boxes matched by intersection over the detection's
area and never counted, area ranges by the ground truth's `area` field (small < 32^2 <= medium <
96^2 <= large). Figures in percent, -1 where a range holds no ground truth.
"""
from typing import Dict

import numpy as np

IOU_THRESHOLDS = np.linspace(0.5, 0.95, 10)
RECALL_POINTS = np.linspace(0.0, 1.0, 101)
AREA_RANGES = {"all": (0.0, 1e10), "small": (0.0, 32.0**2), "medium": (32.0**2, 96.0**2), "large": (96.0**2, 1e10)}


def _ious(dt: np.ndarray, gt: np.ndarray, crowd: np.ndarray) -> np.ndarray:
    """dt, gt: [n, 4] xywh -> [n_dt, n_gt]; crowd columns use the detection's area as the union."""
    if len(dt) == 0 or len(gt) == 0:
        return np.zeros((len(dt), len(gt)))
    d = np.stack([dt[:, 0], dt[:, 1], dt[:, 0] + dt[:, 2], dt[:, 1] + dt[:, 3]], 1)
    g = np.stack([gt[:, 0], gt[:, 1], gt[:, 0] + gt[:, 2], gt[:, 1] + gt[:, 3]], 1)
    w = np.clip(np.minimum(d[:, None, 2], g[None, :, 2]) - np.maximum(d[:, None, 0], g[None, :, 0]), 0, None)
    h = np.clip(np.minimum(d[:, None, 3], g[None, :, 3]) - np.maximum(d[:, None, 1], g[None, :, 1]), 0, None)
    inter = w * h
    area_d = (dt[:, 2] * dt[:, 3])[:, None]
    area_g = (gt[:, 2] * gt[:, 3])[None, :]
    union = np.where(crowd[None, :], area_d, area_d + area_g - inter)
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def _evaluate_image(dt, scores, gt, gt_area, crowd, area_range, max_dets):
    """Per IoU threshold: (scores, matched?, ignored?) of the detections, and the counted GT number."""
    lo, hi = area_range
    gt_ignore = crowd | (gt_area < lo) | (gt_area > hi)
    order_g = np.argsort(gt_ignore, kind="mergesort")  # counted ground truth first
    gt, gt_ignore, crowd_s = gt[order_g], gt_ignore[order_g], crowd[order_g]
    order_d = np.argsort(-scores, kind="mergesort")[:max_dets]
    dt, scores = dt[order_d], scores[order_d]
    ious = _ious(dt, gt, crowd_s)
    n_t, n_d, n_g = len(IOU_THRESHOLDS), len(dt), len(gt)
    dt_matched = np.zeros((n_t, n_d), dtype=bool)
    dt_ignore = np.zeros((n_t, n_d), dtype=bool)
    for t, thr in enumerate(IOU_THRESHOLDS):
        gt_taken = np.zeros(n_g, dtype=bool)
        for d in range(n_d):
            best, m = min(thr, 1 - 1e-10), -1
            for g in range(n_g):
                if gt_taken[g] and not crowd_s[g]:
                    continue
                if m > -1 and not gt_ignore[m] and gt_ignore[g]:
                    break  # past the counted ground truth, and one is already matched
                if ious[d, g] < best:
                    continue
                best, m = ious[d, g], g
            if m == -1:
                continue
            dt_ignore[t, d] = gt_ignore[m]
            dt_matched[t, d] = True
            gt_taken[m] = True
    area_d = dt[:, 2] * dt[:, 3] if n_d else np.zeros(0)
    outside = (area_d < lo) | (area_d > hi)
    dt_ignore |= (~dt_matched) & outside[None, :]
    return scores, dt_matched, dt_ignore, int((~gt_ignore).sum())


def evaluate(gt_by_image: Dict[int, dict], dt_by_image: Dict[int, dict], max_dets: int = 100) -> Dict[str, float]:
    """gt_by_image[id] = {"boxes": [n,4] xywh, "area": [n], "crowd": [n] bool};
    dt_by_image[id] = {"boxes": [n,4] xywh, "scores": [n]}. Images are those of gt_by_image.
    Returns AP, AP50, AP75, AP_S, AP_M, AP_L in percent."""
    results = {}
    for name, rng in AREA_RANGES.items():
        all_scores, all_matched, all_ignore, n_gt = [], [], [], 0
        for image_id, g in gt_by_image.items():
            d = dt_by_image.get(image_id, {"boxes": np.zeros((0, 4)), "scores": np.zeros(0)})
            s, m, ig, n = _evaluate_image(np.asarray(d["boxes"], float).reshape(-1, 4), np.asarray(d["scores"], float),
                                          np.asarray(g["boxes"], float).reshape(-1, 4), np.asarray(g["area"], float),
                                          np.asarray(g["crowd"], bool), rng, max_dets)
            all_scores.append(s)
            all_matched.append(m)
            all_ignore.append(ig)
            n_gt += n
        if n_gt == 0:
            results[name] = np.full(len(IOU_THRESHOLDS), -1.0)
            continue
        scores = np.concatenate(all_scores)
        order = np.argsort(-scores, kind="mergesort")
        matched = np.concatenate(all_matched, axis=1)[:, order]
        ignore = np.concatenate(all_ignore, axis=1)[:, order]
        per_t = []
        for t in range(len(IOU_THRESHOLDS)):
            tp = np.cumsum(matched[t] & ~ignore[t])
            fp = np.cumsum(~matched[t] & ~ignore[t])
            recall = tp / n_gt
            precision = tp / np.maximum(tp + fp, np.spacing(1))
            precision = np.maximum.accumulate(precision[::-1])[::-1] if len(precision) else precision
            idx = np.searchsorted(recall, RECALL_POINTS, side="left")
            q = np.array([precision[i] if i < len(precision) else 0.0 for i in idx])
            per_t.append(q.mean())
        results[name] = np.array(per_t)
    pct = lambda a: float(100 * a.mean()) if a[0] >= 0 else -1.0
    return {"AP": pct(results["all"]), "AP50": float(100 * results["all"][0]) if results["all"][0] >= 0 else -1.0,
            "AP75": float(100 * results["all"][5]) if results["all"][0] >= 0 else -1.0,
            "AP_S": pct(results["small"]), "AP_M": pct(results["medium"]), "AP_L": pct(results["large"])}
