"""Tests of the FFD training code (training/ffd): the Hungarian matcher against brute force, box
conversions, the COCO scorer on cases with known answers, the preprocessing geometry that the C++
detector repeats, the assignment's centre prior, and the model's shapes and export round trip."""
import itertools
import os
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "training", "ffd"))

import boxes  # noqa: E402
from coco_eval import evaluate  # noqa: E402
from data import PAD_VALUE, preprocess, source_photo, split_sources  # noqa: E402
from matcher import hungarian  # noqa: E402


def brute_force(cost):
    n, m = cost.shape
    best = np.inf
    if n <= m:
        for cols in itertools.permutations(range(m), n):
            best = min(best, sum(cost[i, c] for i, c in enumerate(cols)))
    else:
        for rows in itertools.permutations(range(n), m):
            best = min(best, sum(cost[r, j] for j, r in enumerate(rows)))
    return best


class HungarianTest(unittest.TestCase):
    def test_matches_brute_force_on_random_matrices(self):
        rng = np.random.default_rng(7)
        for trial in range(300):
            n, m = int(rng.integers(1, 6)), int(rng.integers(1, 7))
            cost = rng.normal(size=(n, m)) * 10
            if trial % 3 == 0:
                cost = np.round(cost)  # ties
            rows, cols = hungarian(cost)
            self.assertEqual(len(rows), min(n, m))
            self.assertEqual(len(set(rows.tolist())), len(rows))
            self.assertEqual(len(set(cols.tolist())), len(cols))
            self.assertAlmostEqual(cost[rows, cols].sum(), brute_force(cost), places=9)

    def test_known_assignment(self):
        cost = np.array([[4, 1, 3], [2, 0, 5], [3, 2, 2]], dtype=float)
        rows, cols = hungarian(cost)
        self.assertEqual(cols.tolist(), [1, 0, 2])

    def test_empty_and_bad_input(self):
        rows, cols = hungarian(np.zeros((0, 4)))
        self.assertEqual(len(rows), 0)
        with self.assertRaises(ValueError):
            hungarian(np.array([[np.inf, 1.0]]))
        with self.assertRaises(ValueError):
            hungarian(np.zeros(3))


class BoxTest(unittest.TestCase):
    def test_conversions_round_trip(self):
        xywh = np.array([[10, 20, 30, 40], [0, 0, 1, 1]], dtype=float)
        np.testing.assert_allclose(boxes.xyxy_to_xywh(boxes.xywh_to_xyxy(xywh)), xywh)
        np.testing.assert_allclose(boxes.xywh_to_xyxy(xywh)[0], [10, 20, 40, 60])
        # an inclusive pixel box 5..9 covers five pixels: edges 5 and 10
        np.testing.assert_allclose(boxes.inclusive_to_xyxy([[5, 5, 9, 7]])[0], [5, 5, 10, 8])

    def test_giou(self):
        import torch
        a = np.array([[0, 0, 10, 10]], float)
        b = np.array([[5, 0, 15, 10], [20, 20, 30, 30]], float)
        g = boxes.generalized_iou(torch.tensor(a), torch.tensor(b))[0].numpy()
        self.assertAlmostEqual(g[0], 50 / 150)
        self.assertAlmostEqual(g[1], 0 - (900 - 200) / 900)


def gt_of(list_of_xywh):
    return {i: {"boxes": np.array(b, float).reshape(-1, 4), "area": np.array([w * h for _, _, w, h in b], float),
                "crowd": np.zeros(len(b), bool)} for i, b in enumerate(list_of_xywh)}


class CocoEvalTest(unittest.TestCase):
    def test_perfect_and_none(self):
        gt = gt_of([[[0, 0, 40, 40], [100, 100, 20, 20]], [[50, 50, 100, 100]]])
        dt = {i: {"boxes": g["boxes"], "scores": np.linspace(0.9, 0.5, len(g["boxes"]))} for i, g in gt.items()}
        r = evaluate(gt, dt)
        self.assertAlmostEqual(r["AP"], 100.0)
        self.assertAlmostEqual(r["AP_S"], 100.0)
        self.assertAlmostEqual(r["AP_M"], 100.0)
        self.assertAlmostEqual(r["AP_L"], 100.0)
        self.assertEqual(evaluate(gt, {})["AP"], 0.0)

    def test_half_found_and_duplicates(self):
        gt = gt_of([[[0, 0, 40, 40], [100, 100, 40, 40]]])
        # one apple found; recall reaches 0.5 at precision 1: 51 of 101 recall points
        r = evaluate(gt, {0: {"boxes": np.array([[0, 0, 40, 40]], float), "scores": np.array([0.9])}})
        self.assertAlmostEqual(r["AP50"], 100 * 51 / 101)
        # a second box on a found apple is a false positive: hit, duplicate, hit gives precision 1
        # up to recall .5 and 2/3 at recall 1
        dup = {0: {"boxes": np.array([[0, 0, 40, 40], [1, 1, 40, 40], [100, 100, 40, 40]], float),
                   "scores": np.array([0.9, 0.8, 0.7])}}
        self.assertAlmostEqual(evaluate(gt, dup)["AP50"], 100 * (51 + 50 * 2 / 3) / 101)

    def test_at_most_100_detections_per_image(self):
        gt = gt_of([[[0, 0, 40, 40]]])
        noise = np.array([[300, 300, 10, 10]] * 100, float)
        dt = {0: {"boxes": np.vstack([noise, [[0, 0, 40, 40]]]), "scores": np.r_[np.full(100, 0.9), 0.1]}}
        self.assertEqual(evaluate(gt, dt)["AP"], 0.0)  # the true box is the 101st: cut


class PreprocessTest(unittest.TestCase):
    def test_scale_and_padding(self):
        x, s = preprocess(np.zeros((640, 640, 3), np.uint8), 320)
        self.assertEqual(x.shape, (3, 320, 320))
        self.assertEqual(s, 0.5)
        x, s = preprocess(np.full((240, 320, 3), 255, np.uint8), 320)
        self.assertEqual(x.shape, (3, 256, 320))
        self.assertEqual(s, 1.0)
        self.assertTrue(np.all(x[:, :240] == 1.0))
        self.assertTrue(np.all(x[:, 240:] == PAD_VALUE))

    def test_split_by_source_photo(self):
        gt = {"images": [{"file_name": f"DSC_{p}_x_{k}.jpg"} for p in range(10) for k in range(5)]}
        train, val = split_sources(gt, 0.2, 1)
        self.assertEqual(len(val), 2)
        self.assertFalse(set(train) & set(val))
        self.assertEqual(source_photo("DSC_1042_17kv1r16k_13.jpg"), "DSC_1042_17kv1r16k")


class ModelTest(unittest.TestCase):
    def test_shapes_centre_prior_and_export_round_trip(self):
        import torch
        from losses import candidates
        from model import FFD, STRIDE, query_centres
        torch.manual_seed(0)
        model = FFD().eval()
        x = torch.rand(1, 3, 256, 320)
        scores, b = model(x)
        self.assertEqual(tuple(scores.shape), (1, (256 // STRIDE) * (320 // STRIDE)))
        self.assertEqual(tuple(b.shape), (1, scores.shape[1], 4))
        self.assertTrue(bool(((scores >= 0) & (scores <= 1)).all()))
        self.assertTrue(bool((b[..., 2] >= b[..., 0]).all()))
        # a tiny apple still has one candidate query (its box grown to a stride)
        c = candidates(torch.tensor([[100.0, 100.0, 104.0, 104.0]]), query_centres(256, 320), float(STRIDE))
        self.assertEqual(int(c.sum()), 1)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "m.pt")
            torch.jit.freeze(torch.jit.script(model)).save(path)
            s2, b2 = torch.jit.optimize_for_inference(torch.jit.load(path))(x)
        self.assertLess(float((s2 - scores).abs().max()), 1e-4)
        self.assertLess(float((b2 - b).abs().max()), 1e-2)


if __name__ == "__main__":
    unittest.main()
