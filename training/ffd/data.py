"""Training data for FFD: real orchard photos, simulator frames, and apples copied between them.

- Real: ../shared/data/applebbch81_dev, 640x640 crops of 101 source photos, split train/validation
  by source photo (never by crop: overlapping crops of one photo on both sides would make the
  validation figure meaningless).
- Synthetic: RGB-D colour frames that `dronebee sim record` writes (rgbd0/ with labels.csv), the
  simulator's exact boxes of the visible part of every apple; recorded on seeds no figure uses.
- Copy-paste: apples cut from the real training photos (elliptical soft mask inside their box)
  pasted onto simulator frames and real photos, so the network sees real apple skin on rendered
  backgrounds and does not learn the renderer's look.

Every sample is drawn from a generator seeded with (seed, iteration, slot), so a resumed run sees
the same stream as an uninterrupted one.
"""
import csv
import json
import os
from collections import defaultdict
from typing import Dict, List, Tuple

import cv2
import numpy as np

from boxes import inclusive_to_xyxy

CANVAS = 320          # training input, square; inference keeps the aspect and pads to 32
PAD_VALUE = 0.5       # grey, in [0, 1]; the same value pads at inference (the model's sidecar)
MIN_BOX_PX = 3.0      # boxes smaller than this after augmentation are dropped


def source_photo(file_name: str) -> str:
    """The source photo of a crop: the name without its last `_N`."""
    return os.path.splitext(file_name)[0].rsplit("_", 1)[0]


def split_sources(gt: dict, val_fraction: float, seed: int) -> Tuple[List[str], List[str]]:
    sources = sorted({source_photo(im["file_name"]) for im in gt["images"]})
    rng = np.random.default_rng(seed)
    rng.shuffle(sources)
    n_val = max(1, int(round(val_fraction * len(sources))))
    return sorted(sources[n_val:]), sorted(sources[:n_val])


class RealPhotos:
    """The crops of the given source photos, decoded once and kept in memory (RGB uint8)."""

    def __init__(self, root: str, sources: List[str]):
        gt = json.load(open(os.path.join(root, "instances.json")))
        keep = set(sources)
        boxes = defaultdict(list)
        for a in gt["annotations"]:
            x, y, w, h = a["bbox"]
            boxes[a["image_id"]].append([x, y, x + w, y + h])
        self.images, self.boxes, self.infos = [], [], []
        for im in sorted(gt["images"], key=lambda i: i["file_name"]):
            if source_photo(im["file_name"]) not in keep:
                continue
            bgr = cv2.imread(os.path.join(root, "images", im["file_name"]), cv2.IMREAD_COLOR)
            if bgr is None:
                raise RuntimeError(f"{im['file_name']}: cannot read the image")
            self.images.append(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
            self.boxes.append(np.array(boxes[im["id"]], dtype=np.float32).reshape(-1, 4))
            self.infos.append(im)

    def __len__(self):
        return len(self.images)


class SimFrames:
    """Every `every`-th labelled colour frame of the recorded folders (each holding mav0/rgbd0)."""

    def __init__(self, folders: List[str], every: int = 6, min_visible_pixels: int = 25):
        self.paths, self.boxes = [], []
        for folder in folders:
            rgbd = os.path.join(folder, "mav0", "rgbd0")
            labels = defaultdict(list)
            with open(os.path.join(rgbd, "labels.csv")) as f:
                for row in csv.reader(f):
                    if not row or row[0].startswith("#"):
                        continue
                    if int(row[6]) < min_visible_pixels:
                        continue
                    labels[int(row[0])].append([float(v) for v in row[2:6]])  # inclusive px
            with open(os.path.join(rgbd, "data.csv")) as f:
                rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
            for k, row in enumerate(rows):
                if k % every:
                    continue
                self.paths.append(os.path.join(rgbd, row[1]))
                self.boxes.append(inclusive_to_xyxy(labels.get(int(row[0]), [])).astype(np.float32))
        self.cache: Dict[int, np.ndarray] = {}

    def __len__(self):
        return len(self.paths)

    def image(self, i: int) -> np.ndarray:
        if i not in self.cache:
            bgr = cv2.imread(self.paths[i], cv2.IMREAD_COLOR)
            if bgr is None:
                raise RuntimeError(f"{self.paths[i]}: cannot read the image")
            self.cache[i] = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        return self.cache[i]


class ApplePatches:
    """Apples cut from real photos: whole ones (not touching the crop border), 16 px or more."""

    def __init__(self, photos: RealPhotos, min_size: int = 16):
        self.patches = []
        for img, boxes in zip(photos.images, photos.boxes):
            h, w = img.shape[:2]
            for x0, y0, x1, y1 in boxes:
                if x0 < 2 or y0 < 2 or x1 > w - 2 or y1 > h - 2 or min(x1 - x0, y1 - y0) < min_size:
                    continue
                self.patches.append(img[int(y0):int(np.ceil(y1)), int(x0):int(np.ceil(x1))].copy())

    def __len__(self):
        return len(self.patches)


def _warp(img: np.ndarray, boxes: np.ndarray, scale: float, tx: float, ty: float, flip: bool):
    """Scale by `scale`, shift by (tx, ty), optionally mirror, onto the square canvas (float RGB 0..1)."""
    m = np.array([[scale, 0, tx], [0, scale, ty]], dtype=np.float64)
    if flip:
        m = np.array([[-1, 0, CANVAS], [0, 1, 0]], dtype=np.float64) @ np.vstack([m, [0, 0, 1]])
    interp = cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR
    out = cv2.warpAffine(img, m, (CANVAS, CANVAS), flags=interp, borderMode=cv2.BORDER_CONSTANT,
                         borderValue=(int(255 * PAD_VALUE),) * 3)
    if len(boxes):
        xs = boxes[:, [0, 2]] * m[0, 0] + m[0, 2]
        ys = boxes[:, [1, 3]] * m[1, 1] + m[1, 2]
        b = np.stack([xs.min(1), ys.min(1), xs.max(1), ys.max(1)], 1)
        area = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
        c = np.clip(b, 0, CANVAS)
        kept = (c[:, 2] - c[:, 0]) * (c[:, 3] - c[:, 1])
        ok = (kept >= 0.4 * area) & (c[:, 2] - c[:, 0] >= MIN_BOX_PX) & (c[:, 3] - c[:, 1] >= MIN_BOX_PX)
        boxes = c[ok]
    return out, boxes.astype(np.float32).reshape(-1, 4)


def _colour_jitter(img: np.ndarray, rng: np.random.Generator, strength: float) -> np.ndarray:
    """HSV jitter (small hue: apples must stay apple-coloured), contrast, noise, sometimes blur."""
    hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV).astype(np.float32)
    hsv[..., 0] = (hsv[..., 0] + rng.uniform(-6, 6) * strength) % 180
    hsv[..., 1] *= rng.uniform(1 - 0.4 * strength, 1 + 0.4 * strength)
    hsv[..., 2] *= rng.uniform(1 - 0.4 * strength, 1 + 0.3 * strength)
    out = cv2.cvtColor(np.clip(hsv, 0, 255).astype(np.uint8), cv2.COLOR_HSV2RGB).astype(np.float32)
    mean = out.mean()
    out = (out - mean) * rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength) + mean
    if rng.random() < 0.3 * strength:
        k = int(rng.choice([3, 5]))
        out = cv2.GaussianBlur(out, (k, k), 0)
    if rng.random() < 0.5 * strength:
        out += rng.normal(0, rng.uniform(2, 8), out.shape).astype(np.float32)
    return np.clip(out, 0, 255).astype(np.uint8)


def _paste(canvas: np.ndarray, boxes: np.ndarray, patches: ApplePatches, rng: np.random.Generator, count: int):
    """Pastes up to `count` real apples where they cover no labelled apple by more than 20 %."""
    out = canvas.astype(np.float32)
    new = [boxes]
    for _ in range(count):
        patch = patches.patches[int(rng.integers(len(patches)))]
        size = float(np.exp(rng.uniform(np.log(8), np.log(80))))
        s = size / max(patch.shape[:2])
        w, h = max(3, int(round(patch.shape[1] * s))), max(3, int(round(patch.shape[0] * s)))
        if w >= CANVAS or h >= CANVAS:
            continue
        x0, y0 = int(rng.integers(0, CANVAS - w)), int(rng.integers(0, CANVAS - h))
        cand = np.array([[x0, y0, x0 + w, y0 + h]], dtype=np.float32)
        existing = np.concatenate(new, 0)
        if len(existing):
            lt = np.maximum(existing[:, :2], cand[:, :2])
            rb = np.minimum(existing[:, 2:], cand[:, 2:])
            inter = np.clip(rb - lt, 0, None).prod(1)
            area = (existing[:, 2:] - existing[:, :2]).prod(1)
            if np.any(inter > 0.2 * area) or np.any(inter > 0.2 * w * h):
                continue
        p = cv2.resize(patch, (w, h), interpolation=cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR).astype(np.float32)
        yy, xx = np.mgrid[0:h, 0:w]
        r = ((xx + 0.5 - w / 2) / (w / 2)) ** 2 + ((yy + 0.5 - h / 2) / (h / 2)) ** 2
        alpha = np.clip((1.15 - r) / 0.3, 0, 1)[..., None]  # soft elliptical edge
        roi = out[y0:y0 + h, x0:x0 + w]
        out[y0:y0 + h, x0:x0 + w] = alpha * p + (1 - alpha) * roi
        new.append(cand)
    return np.clip(out, 0, 255).astype(np.uint8), np.concatenate(new, 0).astype(np.float32)


class SampleMixer:
    """Draws one training sample (canvas uint8 RGB, boxes x1 y1 x2 y2) from the mix."""

    def __init__(self, real: RealPhotos, sim: SimFrames, patches: ApplePatches, mix: Dict[str, float]):
        self.real, self.sim, self.patches = real, sim, patches
        kinds = [k for k, v in mix.items() if v > 0 and (k.startswith("real") or len(sim))]
        p = np.array([mix[k] for k in kinds], dtype=np.float64)
        self.kinds, self.p = kinds, p / p.sum()

    def sample(self, rng: np.random.Generator):
        kind = self.kinds[int(rng.choice(len(self.kinds), p=self.p))]
        flip = bool(rng.random() < 0.5)
        if kind.startswith("real"):
            i = int(rng.integers(len(self.real)))
            img, boxes = self.real.images[i], self.real.boxes[i]
            scale = float(np.exp(rng.uniform(np.log(0.33), np.log(0.8))))  # validation runs at 0.5
            strength = 0.7
        else:
            i = int(rng.integers(len(self.sim)))
            img, boxes = self.sim.image(i), self.sim.boxes[i]
            scale = float(np.exp(rng.uniform(np.log(0.7), np.log(1.6))))
            strength = 1.0
        sw, sh = img.shape[1] * scale, img.shape[0] * scale
        tx = rng.uniform(min(0, CANVAS - sw), max(0, CANVAS - sw))
        ty = rng.uniform(min(0, CANVAS - sh), max(0, CANVAS - sh))
        canvas, boxes = _warp(img, boxes, scale, tx, ty, flip)
        if kind.endswith("paste") and len(self.patches):
            canvas, boxes = _paste(canvas, boxes, self.patches, rng, int(rng.integers(2, 9)))
        return _colour_jitter(canvas, rng, strength), boxes


def preprocess(rgb: np.ndarray, input_size: int, multiple: int = 32):
    """What inference does (perception/ffd_detector.cpp does the same): the longer side scaled to
    `input_size`, pad right and bottom to a multiple of 32 with PAD_VALUE. Returns (float CHW, scale)."""
    h, w = rgb.shape[:2]
    scale = input_size / max(h, w)
    if scale != 1.0:
        # rounded half away from zero, as the C++ side (std::lround) does
        size = (int(np.floor(w * scale + 0.5)), int(np.floor(h * scale + 0.5)))
        rgb = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR)
    h2, w2 = rgb.shape[:2]
    H, W = -(-h2 // multiple) * multiple, -(-w2 // multiple) * multiple
    out = np.full((H, W, 3), PAD_VALUE, dtype=np.float32)
    out[:h2, :w2] = rgb.astype(np.float32) / 255.0
    return out.transpose(2, 0, 1).copy(), scale
