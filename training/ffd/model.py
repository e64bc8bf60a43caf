"""FFD, the paper's single-stage, single-scale, anchor-free and NMS-free fruit detector.

The paper (Kumar & Behera, RA-L 2024) describes the parts but publishes no code, query count or
loss; what is ours is said so here and justified in docs/perception/ffd_model_card.md.

- Backbone: VGG-style, five stages of {2,2,3,3,4} 3x3 conv + BN + ReLU with {16,32,64,128,256}
  channels; the first conv of each stage has stride 2 (paper: "stride 2 per stage"), so the last
  stage is at stride 32.
- Latent Object Representation (LOR), ours in detail: the stride-32 map is brought up to stride 16
  and added to the stride-16 map (one cheap 1x1 projection each), then Cross-Channel Global Context
  (CCGC): the map's global average, through a small MLP, both gates every channel and adds a global
  context vector to every position. Every position of the result is one object query: a fixed set
  of (H/16)*(W/16) queries, anchored at its cell centre, made without attention.
- Query Transformation (QT): two residual blocks that refine each query with its 3x3 neighbourhood
  (depthwise conv, so a query can see the neighbours it competes with for one apple, which is what
  lets a one-to-one trained detector do without NMS) and a per-query MLP.
- Heads: a feed-forward class head (one logit, apple) and a box head (distances from the query's
  cell centre to the four sides, in strides). A second class head is trained one-to-many only
  (more positives per apple, meant to speed up convergence; the ablation in
  docs/perception/ffd.md found it did not at 500 iterations) and is not used at inference.

forward() takes RGB in [0, 1], shape [B, 3, H, W] with H and W multiples of 32, and returns
(scores [B, N] after the sigmoid, boxes [B, N, 4] as x1, y1, x2, y2 in input pixels).
"""
from typing import List, Tuple

import torch
import torch.nn as nn
import torch.nn.functional as F

STRIDE = 16          # the query grid's stride
BACKBONE_STRIDE = 32  # what input sizes must be a multiple of
STAGE_LAYERS = (2, 2, 3, 3, 4)
STAGE_CHANNELS = (16, 32, 64, 128, 256)
# ImageNet statistics: any fixed normalisation works when training from scratch; these are the
# usual ones, kept inside the model so that callers pass plain RGB in [0, 1].
MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)


def conv_bn_relu(cin: int, cout: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class VggBackbone(nn.Module):
    def __init__(self) -> None:
        super().__init__()
        stages = []
        cin = 3
        for n, c in zip(STAGE_LAYERS, STAGE_CHANNELS):
            layers = [conv_bn_relu(cin, c, 2)] + [conv_bn_relu(c, c) for _ in range(n - 1)]
            stages.append(nn.Sequential(*layers))
            cin = c
        self.stages = nn.ModuleList(stages)

    def forward(self, x: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        c4 = x
        for i, stage in enumerate(self.stages):
            x = stage(x)
            if i == 3:
                c4 = x
        return c4, x  # stride 16 (128 ch), stride 32 (256 ch)


class CrossChannelGlobalContext(nn.Module):
    """Squeeze the whole map to one vector; gate channels with it and add it everywhere."""

    def __init__(self, channels: int, hidden: int = 32) -> None:
        super().__init__()
        self.gate = nn.Sequential(nn.Linear(channels, hidden), nn.ReLU(inplace=True), nn.Linear(hidden, channels))
        self.context = nn.Linear(channels, channels)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        g = x.mean(dim=(2, 3))
        gate = torch.sigmoid(self.gate(g))[:, :, None, None]
        return x * gate + self.context(g)[:, :, None, None]


class LatentObjectRepresentation(nn.Module):
    def __init__(self, dim: int = 128) -> None:
        super().__init__()
        self.lateral4 = nn.Sequential(nn.Conv2d(STAGE_CHANNELS[3], dim, 1, bias=False), nn.BatchNorm2d(dim))
        self.lateral5 = nn.Sequential(nn.Conv2d(STAGE_CHANNELS[4], dim, 1, bias=False), nn.BatchNorm2d(dim))
        self.ccgc = CrossChannelGlobalContext(dim)

    def forward(self, c4: torch.Tensor, c5: torch.Tensor) -> torch.Tensor:
        up = F.interpolate(self.lateral5(c5), size=(c4.shape[2], c4.shape[3]), mode="nearest")
        return self.ccgc(F.relu(self.lateral4(c4) + up))


class QueryBlock(nn.Module):
    def __init__(self, dim: int = 128, expand: int = 2) -> None:
        super().__init__()
        self.neighbours = nn.Sequential(nn.Conv2d(dim, dim, 3, 1, 1, groups=dim, bias=False), nn.BatchNorm2d(dim))
        self.mlp = nn.Sequential(nn.Conv2d(dim, dim * expand, 1), nn.ReLU(inplace=True), nn.Conv2d(dim * expand, dim, 1))

    def forward(self, q: torch.Tensor) -> torch.Tensor:
        q = q + self.neighbours(q)
        return q + self.mlp(q)


def head(dim: int, out: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(dim, dim, 1), nn.ReLU(inplace=True), nn.Conv2d(dim, out, 1))


class FFD(nn.Module):
    def __init__(self, dim: int = 128, query_blocks: int = 2) -> None:
        super().__init__()
        self.stride = float(STRIDE)
        self.register_buffer("mean", torch.tensor(MEAN).view(1, 3, 1, 1))
        self.register_buffer("std", torch.tensor(STD).view(1, 3, 1, 1))
        self.backbone = VggBackbone()
        self.lor = LatentObjectRepresentation(dim)
        self.query_transform = nn.Sequential(*[QueryBlock(dim) for _ in range(query_blocks)])
        self.cls_head = head(dim, 1)
        self.box_head = head(dim, 4)
        self.aux_cls_head = head(dim, 1)  # one-to-many, training only
        prior = -4.6  # sigmoid(-4.6) = 0.01: few queries hold an apple at the start
        nn.init.constant_(self.cls_head[-1].bias, prior)
        nn.init.constant_(self.aux_cls_head[-1].bias, prior)

    def queries(self, x: torch.Tensor) -> torch.Tensor:
        c4, c5 = self.backbone((x - self.mean) / self.std)
        return self.query_transform(self.lor(c4, c5))

    def decode(self, q: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        """(class logits [B, N], boxes [B, N, 4] x1 y1 x2 y2 in input px)."""
        b, _, h, w = q.shape
        logits = self.cls_head(q).flatten(1)
        # exp of at most 6: a box up to 400 strides; torch.minimum, not clamp(max=), which
        # optimize_for_inference in torch 1.13 cannot fold (isDouble assert).
        ltrb = torch.minimum(self.box_head(q), torch.full_like(q[:, :4], 6.0)).exp() * self.stride
        ltrb = ltrb.flatten(2).transpose(1, 2)  # [B, N, 4]
        ys = (torch.arange(h, dtype=q.dtype, device=q.device) + 0.5) * self.stride
        xs = (torch.arange(w, dtype=q.dtype, device=q.device) + 0.5) * self.stride
        cy = ys[:, None].expand(h, w).reshape(1, -1)
        cx = xs[None, :].expand(h, w).reshape(1, -1)
        boxes = torch.stack([cx - ltrb[..., 0], cy - ltrb[..., 1], cx + ltrb[..., 2], cy + ltrb[..., 3]], dim=-1)
        return logits, boxes

    def training_outputs(self, x: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        q = self.queries(x)
        logits, boxes = self.decode(q)
        return logits, boxes, self.aux_cls_head(q).flatten(1)

    def forward(self, x: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        logits, boxes = self.decode(self.queries(x))
        return torch.sigmoid(logits), boxes


def query_centres(height: int, width: int) -> torch.Tensor:
    """[N, 2] (x, y) of every query's cell centre for an input of this size."""
    h, w = height // STRIDE, width // STRIDE
    ys = (torch.arange(h, dtype=torch.float32) + 0.5) * STRIDE
    xs = (torch.arange(w, dtype=torch.float32) + 0.5) * STRIDE
    return torch.stack([xs[None, :].expand(h, w).reshape(-1), ys[:, None].expand(h, w).reshape(-1)], dim=1)


def multiply_accumulates(model: nn.Module, height: int, width: int) -> List[Tuple[str, int]]:
    """MACs of every conv and linear layer for one input, by top-level part (backbone, lor, ...)."""
    totals = {}
    hooks = []

    def hook_for(part: str):
        def hook(mod, inp, out):
            if isinstance(mod, nn.Conv2d):
                macs = out.numel() // out.shape[0] * (mod.in_channels // mod.groups) * mod.kernel_size[0] * mod.kernel_size[1]
            else:
                macs = mod.in_features * mod.out_features
            totals[part] = totals.get(part, 0) + macs
        return hook

    for part, sub in model.named_children():
        for m in sub.modules():
            if isinstance(m, (nn.Conv2d, nn.Linear)):
                hooks.append(m.register_forward_hook(hook_for(part)))
    with torch.no_grad():
        model.eval()(torch.zeros(1, 3, height, width))
    for h in hooks:
        h.remove()
    return sorted(totals.items(), key=lambda kv: -kv[1])
