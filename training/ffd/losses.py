"""FFD's set-prediction loss: one-to-one Hungarian assignment (what lets inference skip NMS),
plus a one-to-many auxiliary branch used in training only (more positives per apple early on).

Assignment cost per (apple, query), as OneNet/DETR: 2 x focal classification cost + 5 x L1 of the
box (coordinates / canvas size) + 2 x (-GIoU), and a large penalty for queries whose cell is not
on the apple (its box grown to at least one stride), a centre prior that makes convergence from
scratch much faster. Losses: sigmoid focal (alpha 0.25, gamma 2) over every query, L1 + GIoU on
the assigned ones, normalised by the number of apples.
"""
from typing import Dict, List

import numpy as np
import torch
import torch.nn.functional as F

from boxes import generalized_iou, paired_giou
from matcher import hungarian

W_CLS, W_L1, W_GIOU, OUTSIDE = 2.0, 5.0, 2.0, 100.0
ALPHA, GAMMA = 0.25, 2.0
ONE_TO_MANY_K = 6
AUX_WEIGHT = 1.0
CENTRE_PRIOR = True  # False (ablation): every query is a candidate for every apple


def focal_cost(prob: torch.Tensor) -> torch.Tensor:
    pos = ALPHA * (1 - prob) ** GAMMA * -(prob + 1e-8).log()
    neg = (1 - ALPHA) * prob ** GAMMA * -(1 - prob + 1e-8).log()
    return pos - neg


def focal_loss(logits: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
    p = torch.sigmoid(logits)
    ce = F.binary_cross_entropy_with_logits(logits, targets, reduction="none")
    p_t = p * targets + (1 - p) * (1 - targets)
    a_t = ALPHA * targets + (1 - ALPHA) * (1 - targets)
    return (a_t * (1 - p_t) ** GAMMA * ce).sum()


def candidates(gt: torch.Tensor, centres: torch.Tensor, stride: float) -> torch.Tensor:
    """[k, N] bool: query cell centre inside the apple's box grown to at least one stride."""
    cx, cy = (gt[:, 0] + gt[:, 2]) / 2, (gt[:, 1] + gt[:, 3]) / 2
    hw = torch.clamp((gt[:, 2] - gt[:, 0]) / 2, min=stride / 2)
    hh = torch.clamp((gt[:, 3] - gt[:, 1]) / 2, min=stride / 2)
    if not CENTRE_PRIOR:
        return torch.ones(len(gt), len(centres), dtype=torch.bool)
    dx = (centres[None, :, 0] - cx[:, None]).abs()
    dy = (centres[None, :, 1] - cy[:, None]).abs()
    return (dx <= hw[:, None]) & (dy <= hh[:, None])


def assignment_cost(prob, boxes, gt, inside, canvas):
    l1 = torch.cdist(gt / canvas, boxes / canvas, p=1)
    giou = generalized_iou(gt, boxes)
    return W_CLS * focal_cost(prob)[None, :] + W_L1 * l1 - W_GIOU * giou + OUTSIDE * (~inside).float()


def one_to_one(cost: np.ndarray, inside: np.ndarray) -> np.ndarray:
    """Query index per apple (-1: none), Hungarian over the candidate queries only."""
    k = cost.shape[0]
    cols = np.nonzero(inside.any(0))[0]
    if len(cols) < k:
        cols = np.arange(cost.shape[1])
    rows, cc = hungarian(cost[:, cols])
    out = np.full(k, -1, dtype=np.int64)
    out[rows] = cols[cc]
    return out


def one_to_many(cost: np.ndarray, inside: np.ndarray, k_per: int) -> np.ndarray:
    """Query -> apple (-1: background): each apple takes its k cheapest candidate queries; a query
    wanted by several apples goes to the cheapest."""
    n = cost.shape[1]
    owner = np.full(n, -1, dtype=np.int64)
    best = np.full(n, np.inf)
    for g in range(cost.shape[0]):
        cand = np.nonzero(inside[g])[0]
        if len(cand) == 0:
            cand = np.argsort(cost[g])[:1]
        take = cand[np.argsort(cost[g, cand])[:k_per]]
        better = cost[g, take] < best[take]
        owner[take[better]] = g
        best[take[better]] = cost[g, take[better]]
    return owner


def ffd_loss(logits, boxes, aux_logits, targets: List[torch.Tensor], centres: torch.Tensor, stride: float,
             canvas: float) -> Dict[str, torch.Tensor]:
    b, n = logits.shape
    cls_t = torch.zeros_like(logits)
    aux_t = torch.zeros_like(aux_logits)
    pred_o2o, gt_o2o, pred_o2m, gt_o2m = [], [], [], []
    n_gt = 0
    with torch.no_grad():
        prob, aux_prob = torch.sigmoid(logits), torch.sigmoid(aux_logits)
    for i, gt in enumerate(targets):
        if len(gt) == 0:
            continue
        n_gt += len(gt)
        with torch.no_grad():
            inside = candidates(gt, centres, stride)
            c = assignment_cost(prob[i], boxes[i], gt, inside, canvas).numpy()
            c_aux = assignment_cost(aux_prob[i], boxes[i], gt, inside, canvas).numpy()
        ins = inside.numpy()
        q = one_to_one(c, ins)
        ok = q >= 0
        cls_t[i, q[ok]] = 1.0
        pred_o2o.append(boxes[i, q[ok]])
        gt_o2o.append(gt[torch.from_numpy(np.nonzero(ok)[0])])
        owner = one_to_many(c_aux, ins, ONE_TO_MANY_K)
        pos = np.nonzero(owner >= 0)[0]
        aux_t[i, pos] = 1.0
        pred_o2m.append(boxes[i, pos])
        gt_o2m.append(gt[torch.from_numpy(owner[pos])])
    norm = float(max(1, n_gt))
    out = {"cls": focal_loss(logits, cls_t) / norm, "aux_cls": AUX_WEIGHT * focal_loss(aux_logits, aux_t) / norm}
    zero = logits.sum() * 0
    for name, preds, gts, w in (("o2o", pred_o2o, gt_o2o, 1.0), ("o2m", pred_o2m, gt_o2m, AUX_WEIGHT)):
        if preds and sum(len(p) for p in preds):
            p, g = torch.cat(preds), torch.cat(gts)
            giou, _ = paired_giou(p, g)
            # the one-to-many branch has ~k positives per apple: average over them instead
            m = norm if name == "o2o" else float(len(p))
            out[name + "_l1"] = w * W_L1 * (p / canvas - g / canvas).abs().sum() / m
            out[name + "_giou"] = w * W_GIOU * (1 - giou).sum() / m
        else:
            out[name + "_l1"] = zero
            out[name + "_giou"] = zero
    out["total"] = sum(v for k, v in out.items())
    return out
