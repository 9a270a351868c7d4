"""The Python binding against the freshly built library (run by ctest)."""
import math
import os
import tempfile
import unittest

import contour_capi as ct

CENTRE = (520000.0, 6700000.0, 1000.0)
SEMI = (40.0, 20.0, 12.0)


def section(axis, offset, vertices=48):
    u, v = (axis + 1) % 3, (axis + 2) % 3
    shrink = math.sqrt(1.0 - (offset / SEMI[axis]) ** 2)
    points = []
    for i in range(vertices):
        angle = 2.0 * math.pi * i / vertices
        p = [0.0, 0.0, 0.0]
        p[axis] = CENTRE[axis] + offset
        p[u] = CENTRE[u] + SEMI[u] * shrink * math.cos(angle)
        p[v] = CENTRE[v] + SEMI[v] * shrink * math.sin(angle)
        points.append(tuple(p))
    return points


def outward(p):
    g = [(p[k] - CENTRE[k]) / SEMI[k] ** 2 for k in range(3)]
    n = math.sqrt(sum(c * c for c in g))
    return tuple(c / n for c in g)


def lens_model():
    model = ct.Model(cell_fraction=1.0 / 50.0)
    sections = {}
    next_id = 1
    for axis, offsets in ((0, (-20.0, 0.0, 20.0)), (1, (-8.0, 8.0)), (2, (-5.0, 0.0, 5.0))):
        for offset in offsets:
            sections[next_id] = section(axis, offset)
            model.add_polyline(next_id, sections[next_id], closed=True)
            next_id += 1
    return model, sections


class ModelTest(unittest.TestCase):
    def test_version_and_abi(self):
        self.assertRegex(ct.version(), r"^\d+\.\d+\.\d+")

    def test_builds_an_outward_model_and_reads_the_mesh(self):
        model, sections = lens_model()
        with model:
            stages = []
            model.update(progress=lambda stage, fraction: stages.append(stage) or True)
            self.assertIn("normals", stages)
            stats = model.stats()
            self.assertEqual(stats["polylines"], len(sections))
            self.assertGreater(stats["nodes"], 20)
            good = total = 0
            for polyline_id, points in sections.items():
                for p, n in zip(points, model.vertex_normals(polyline_id)):
                    truth = outward(p)
                    total += 1
                    good += sum(a * b for a, b in zip(n, truth)) > math.cos(math.radians(15.0))
            self.assertGreaterEqual(good / total, 0.99)
            self.assertTrue(all(0.0 <= node["reliability"] <= 1.0 for node in model.nodes()))
            with model.mesh() as mesh:
                vertices, triangles = mesh.counts()
                self.assertGreater(triangles, 100)
                for x, y, z in mesh.vertices():
                    r = math.sqrt(sum(((c - o) / s) ** 2 for c, o, s in zip((x, y, z), CENTRE, SEMI)))
                    self.assertAlmostEqual(r, 1.0, delta=0.2)
                self.assertTrue(all(max(t) < vertices for t in mesh.triangles()))
                with tempfile.TemporaryDirectory() as scratch:
                    path = os.path.join(scratch, "lens.obj")
                    mesh.save(path)
                    with ct.Mesh.load(path) as loaded:
                        self.assertEqual(loaded.counts(), (vertices, triangles))

    def test_a_pin_is_honoured_and_can_be_taken_back(self):
        model, sections = lens_model()
        with model:
            first = sections[1]
            inward = tuple(-c for c in outward(first[0]))
            model.pin(1, 0, inward)
            model.update()
            self.assertEqual(model.stats()["pinned_segments"], 1)
            n = model.vertex_normals(1)[0]
            self.assertLess(sum(a * b for a, b in zip(n, outward(first[0]))), 0.0)
            model.unpin(1, 0)
            with self.assertRaises(ct.ContourError) as raised:
                model.unpin(1, 0)
            self.assertEqual(raised.exception.code, ct.ENOTFOUND)

    def test_cancelling_and_errors_raise(self):
        model, _ = lens_model()
        with model:
            with self.assertRaises(ct.ContourError) as raised:
                model.update(progress=lambda stage, fraction: False)
            self.assertEqual(raised.exception.code, ct.ECANCELLED)
            with self.assertRaises(ZeroDivisionError):
                model.update(progress=lambda stage, fraction: 1 / 0)
            with self.assertRaises(ct.ContourError) as raised:
                model.stats()
            self.assertEqual(raised.exception.code, ct.EINVAL)
            self.assertIn("ct_model_update", raised.exception.message)
            with self.assertRaises(ct.ContourError) as raised:
                model.add_polyline(99, [(0.0, 0.0, 0.0), (float("nan"), 0.0, 0.0)])
            self.assertIn("vertex 1", raised.exception.message)
            with self.assertRaises(ct.ContourError) as raised:
                model.pin(12345, 0, (0.0, 0.0, 1.0))
            self.assertEqual(raised.exception.code, ct.ENOTFOUND)
            with self.assertRaises(ct.ContourError) as raised:
                model.add_polylines_csv("/nonexistent/P.csv")
            self.assertEqual(raised.exception.code, ct.EIO)

    def test_removing_a_polyline(self):
        model, sections = lens_model()
        with model:
            self.assertEqual(len(model), len(sections))
            model.remove_polyline(3)
            self.assertEqual(len(model), len(sections) - 1)
            model.update()
            with self.assertRaises(ct.ContourError):
                model.vertex_normals(3)

    def test_an_update_solves_only_what_changed_and_equals_a_new_model(self):
        model, sections = lens_model()
        with model:
            model.remove_polyline(3)  # the cross-cut at +20 m comes later
            model.update()
            model.add_polyline(3, sections[3], closed=True)
            model.update()
            stats = model.stats()
            self.assertEqual(stats["update_incremental"], 1)
            self.assertGreater(stats["constraints_added"], 0)
            self.assertGreater(stats["cells_reused"], 0)
            self.assertLess(stats["cells_solved"], stats["cells"])
            probes = []
            for points in sections.values():
                for p in points[::4]:
                    n = outward(p)
                    probes += [tuple(c + d * k for c, k in zip(p, n)) for d in (-2.0, 0.0, 2.0)]
            updated = model.values(probes)
        fresh = ct.Model(cell_fraction=1.0 / 50.0)
        with fresh:
            for polyline_id in [k for k in sections if k != 3] + [3]:  # the same order
                fresh.add_polyline(polyline_id, sections[polyline_id], closed=True)
            fresh.update()
            self.assertEqual(fresh.stats()["update_incremental"], 0)
            rebuilt = fresh.values(probes)
        scale = max(abs(f) for f in rebuilt)
        self.assertGreater(scale, 1.0)
        self.assertLess(max(abs(a - b) for a, b in zip(updated, rebuilt)) / scale, 1e-6)

    def test_a_pin_moves_constraints_solved_on_the_kept_factors(self):
        model, sections = lens_model()
        with model:
            model.update()
            self.assertEqual(model.stats()["cells_moved"], 0)  # solved afresh
            n = outward(sections[1][3])
            tilted = (n[0] + 0.4, n[1], n[2] + 0.2)
            length = math.sqrt(sum(c * c for c in tilted))
            model.pin(1, 3, tuple(c / length for c in tilted))
            model.update()
            stats = model.stats()
            self.assertEqual(stats["update_incremental"], 1)
            self.assertGreater(stats["cells_moved"], 0)
            self.assertLessEqual(stats["cells_moved"], stats["cells_bordered"])
            self.assertGreaterEqual(stats["moved_iterations"], stats["cells_moved"])


if __name__ == "__main__":
    unittest.main()
