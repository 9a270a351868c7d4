"""Sketches through the Python binding: vectorize pixels, georeference into a model."""
import math
import unittest

import contour_capi as ct

FACE = """{"sketch_id": 13, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 30, "face_distance": 12.5},
 "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [500, 600], "sketch": [0, 0]}},
 "polyline_id_offset": 13000}"""


def page_with_a_line(width=400, height=240, row=120):
    pixels = bytearray([255]) * (width * height)
    for y in range(row - 2, row + 3):
        for x in range(50, 350):
            pixels[y * width + x] = 10
    return bytes(pixels), width, height


class SketchTest(unittest.TestCase):
    def test_vectorizes_gray_pixels(self):
        pixels, width, height = page_with_a_line()
        with ct.Sketch.vectorize(pixels, width, height) as sketch:
            lines = sketch.lines()
            self.assertEqual(len(lines), 1)
            _, points = lines[0]
            self.assertTrue(all(abs(y - 120.0) <= 1.0 for _, y in points))
            self.assertGreater(abs(points[0][0] - points[-1][0]), 250.0)
            self.assertEqual(sketch.text_regions(), [])
        with self.assertRaises(ct.ContourError) as raised:
            ct.Sketch.vectorize(pixels, width, height, stride=10)
        self.assertEqual(raised.exception.code, ct.EINVAL)

    def test_a_face_sketch_lands_on_the_face(self):
        with ct.Sketch() as sketch, ct.Model() as model:
            sketch.add_line(1, [(300, 500), (500, 400), (700, 350)])
            report = model.add_sketch(sketch, FACE)
            self.assertEqual(report["polylines_added"], 1)
            (line_id, closed, points), = model.polylines()
            self.assertEqual((line_id, closed), (13001, False))
            ahead = (math.sin(math.radians(30)), math.cos(math.radians(30)))
            face = (520012.4 + 12.5 * ahead[0], 6700031.8 + 12.5 * ahead[1])
            for x, y, _ in points:
                self.assertAlmostEqual((x - face[0]) * ahead[0] + (y - face[1]) * ahead[1], 0.0, places=9)
            with self.assertRaises(ct.ContourError) as raised:
                model.add_sketch(sketch, '{"sketch_id": 1,}')
            self.assertEqual(raised.exception.code, ct.EPARSE)


    def test_each_control_point_has_its_residual(self):
        # A face 10 m north of the station, 100 px a metre; peg 3 (index 2) mistyped 0.2 m high.
        pegs = [(300, 500), (700, 500), (700, 200), (300, 200)]
        points = [[520012.4 + (x - 500) / 100, 6700041.8, 1000.0 + (600 - y) / 100] for x, y in pegs]
        points[2][2] += 0.2
        description = """{"sketch_id": 7, "station": "L1000-XC03", "kind": "face",
 "drift": {"station_point": [520012.4, 6700031.8, 1000.0], "azimuth_deg": 0, "face_distance": 10},
 "control_points": [%s]}""" % ", ".join(
            '{"pixel": [%d, %d], "point": [%.17g, %.17g, %.17g]}' % (x, y, *p) for (x, y), p in zip(pegs, points))
        residuals = ct.georef_residuals(description)
        self.assertEqual([r["index"] for r in residuals], [0, 1, 2, 3])
        worst = max(residuals, key=lambda r: r["in_plane"])
        self.assertEqual(worst["index"], 2)
        self.assertTrue(all(abs(r["off_plane"]) < 1e-9 for r in residuals))
        with ct.Sketch() as sketch, ct.Model() as model:
            sketch.add_line(1, [(300, 400), (700, 300)])
            report = model.add_sketch(sketch, description)
        rms = math.sqrt(sum(r["in_plane"] ** 2 for r in residuals) / len(residuals))
        self.assertAlmostEqual(report["rms"], rms, places=12)
        with self.assertRaises(ct.ContourError) as raised:
            ct.georef_residuals('{"sketch_id": 1,}')
        self.assertEqual(raised.exception.code, ct.EPARSE)


if __name__ == "__main__":
    unittest.main()
