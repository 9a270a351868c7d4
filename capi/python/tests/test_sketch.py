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


if __name__ == "__main__":
    unittest.main()
