"""Python binding of libcontour's C ABI (contour.h), with ctypes only.

    from contour_capi import Model
    with Model(cell_fraction=1 / 60) as model:
        model.add_polyline(1, [(520000.0, 6700000.0, 1000.0), ...], closed=True)
        model.pin(1, 0, (0.0, 1.0, 0.0))
        model.update(progress=lambda stage, fraction: True)
        mesh = model.mesh()
        mesh.save("orebody.ply")

The library is found from $CONTOUR_LIBRARY, or else as libcontour.so.0 on
the loader's path. Every failure raises ContourError with the library's
status code and message; nothing in the library ever aborts the interpreter.
"""
import ctypes
import os

ABI_VERSION = 0

OK = 0
EINVAL, ENOMEM, EIO, EPARSE, EUNSUPPORTED, ENUMERICAL, EDEGENERATE, ECANCELLED, ENOTFOUND, EINTERNAL, EDEVICE = range(-1, -12, -1)

NORMALS_IMPROVED, NORMALS_STANDARD_PCA = 0, 1
SURFACE_CLOSED_BODY, SURFACE_OPEN = 0, 1


class ContourError(Exception):
    """A ct_* call failed: .code is the CT_E* status, .message the library's text."""

    def __init__(self, code, message):
        super().__init__(f"{message} ({_lib().ct_status_name(code).decode()})")
        self.code = code
        self.message = message


class _ModelOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("normal_method", ctypes.c_int32), ("surface", ctypes.c_int32),
                ("crossing_tolerance", ctypes.c_double), ("cell_size", ctypes.c_double),
                ("cell_fraction", ctypes.c_double), ("simplify_error_fraction", ctypes.c_double),
                ("threads", ctypes.c_int32)]


class _ModelStats(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("polylines", ctypes.c_int32), ("nodes", ctypes.c_int32),
                ("pieces", ctypes.c_int32), ("components", ctypes.c_int32), ("pinned_segments", ctypes.c_int32),
                ("constraints", ctypes.c_int32), ("cell_size", ctypes.c_double), ("seconds_normals", ctypes.c_double),
                ("seconds_solve", ctypes.c_double), ("seconds_mesh", ctypes.c_double), ("seconds_remesh", ctypes.c_double),
                ("update_incremental", ctypes.c_int32), ("constraints_added", ctypes.c_int32),
                ("constraints_removed", ctypes.c_int32), ("cells", ctypes.c_int32), ("cells_solved", ctypes.c_int32),
                ("cells_bordered", ctypes.c_int32), ("cells_reused", ctypes.c_int32),
                ("cells_moved", ctypes.c_int32), ("moved_iterations", ctypes.c_int32)]


class _Node(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double), ("z", ctypes.c_double), ("nx", ctypes.c_double),
                ("ny", ctypes.c_double), ("nz", ctypes.c_double), ("reliability", ctypes.c_double),
                ("degree", ctypes.c_int32), ("has_pinned_neighbour", ctypes.c_int32)]


class _PinSuggestion(ctypes.Structure):
    _fields_ = [("polyline_id", ctypes.c_int64), ("segment", ctypes.c_int32), ("nx", ctypes.c_double),
                ("ny", ctypes.c_double), ("nz", ctypes.c_double), ("settled_length", ctypes.c_double),
                ("score", ctypes.c_double)]


class _VectorizeOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("crop", ctypes.c_int32), ("crop_x", ctypes.c_int32),
                ("crop_y", ctypes.c_int32), ("crop_width", ctypes.c_int32), ("crop_height", ctypes.c_int32),
                ("corners", ctypes.c_double * 8)]


class _GeorefReport(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("polylines_added", ctypes.c_int32),
                ("polylines_replaced", ctypes.c_int32), ("redundancy", ctypes.c_int32), ("rms", ctypes.c_double)]


class _GeorefResidual(ctypes.Structure):
    _fields_ = [("index", ctypes.c_int32), ("in_plane", ctypes.c_double), ("off_plane", ctypes.c_double)]


PIXELS_GRAY8, PIXELS_BGR8, PIXELS_RGB8, PIXELS_BGRA8 = 1, 2, 3, 4
_CHANNELS = {PIXELS_GRAY8: 1, PIXELS_BGR8: 3, PIXELS_RGB8: 3, PIXELS_BGRA8: 4}

_PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double)
_LIB = None


def _declare(lib):
    p, i, sz, dbl, i64, i32 = ctypes.c_void_p, ctypes.c_int, ctypes.c_size_t, ctypes.c_double, ctypes.c_int64, ctypes.c_int32
    psz = ctypes.POINTER(sz)
    signatures = {
        "ct_version": (ctypes.c_char_p, []), "ct_abi_version": (i, []), "ct_last_error": (ctypes.c_char_p, []),
        "ct_last_error_code": (i, []), "ct_status_name": (ctypes.c_char_p, [i]),
        "ct_model_options_init": (i, [ctypes.POINTER(_ModelOptions)]),
        "ct_model_create": (i, [ctypes.POINTER(_ModelOptions), ctypes.POINTER(p)]),
        "ct_model_free": (None, [p]),
        "ct_model_add_polyline": (i, [p, i64, ctypes.POINTER(dbl), sz, sz, i]),
        "ct_model_remove_polyline": (i, [p, i64]), "ct_model_polyline_count": (i, [p, psz]),
        "ct_model_add_polylines_csv": (i, [p, ctypes.c_char_p]),
        "ct_model_pin": (i, [p, i64, i32, dbl, dbl, dbl]), "ct_model_unpin": (i, [p, i64, i32]),
        "ct_model_add_pins_csv": (i, [p, ctypes.c_char_p]),
        "ct_model_update": (i, [p, _PROGRESS, p]),
        "ct_model_stats_get": (i, [p, ctypes.POINTER(_ModelStats)]),
        "ct_model_vertex_normals": (i, [p, i64, ctypes.POINTER(dbl), sz, psz]),
        "ct_model_write_normals_csv": (i, [p, ctypes.c_char_p]),
        "ct_model_nodes": (i, [p, ctypes.POINTER(_Node), sz, psz]),
        "ct_model_suggested_pins": (i, [p, ctypes.POINTER(_PinSuggestion), sz, psz]),
        "ct_model_mesh": (i, [p, ctypes.POINTER(p)]),
        "ct_model_values": (i, [p, ctypes.POINTER(dbl), sz, sz, ctypes.POINTER(dbl)]),
        "ct_mesh_free": (None, [p]), "ct_mesh_counts": (i, [p, psz, psz]),
        "ct_mesh_vertices": (i, [p, ctypes.POINTER(dbl), sz]),
        "ct_mesh_triangles": (i, [p, ctypes.POINTER(ctypes.c_uint32), sz]),
        "ct_mesh_save": (i, [p, ctypes.c_char_p]), "ct_mesh_load": (i, [ctypes.c_char_p, ctypes.POINTER(p)]),
        "ct_model_polyline": (i, [p, sz, ctypes.POINTER(i64), ctypes.POINTER(i), ctypes.POINTER(dbl), sz, psz]),
        "ct_vectorize_options_init": (i, [ctypes.POINTER(_VectorizeOptions)]),
        "ct_vectorize": (i, [ctypes.c_char_p, i32, i32, sz, i32, ctypes.POINTER(_VectorizeOptions), ctypes.POINTER(p)]),
        "ct_vectorize_file": (i, [ctypes.c_char_p, ctypes.POINTER(_VectorizeOptions), ctypes.POINTER(p)]),
        "ct_sketch_create": (i, [ctypes.POINTER(p)]), "ct_sketch_free": (None, [p]),
        "ct_sketch_add_line": (i, [p, i64, ctypes.POINTER(dbl), sz, sz]),
        "ct_sketch_line_count": (i, [p, psz]),
        "ct_sketch_line": (i, [p, sz, ctypes.POINTER(i64), ctypes.POINTER(dbl), sz, psz]),
        "ct_sketch_text_regions": (i, [p, ctypes.POINTER(dbl), sz, psz]),
        "ct_model_add_sketch": (i, [p, p, ctypes.c_char_p, ctypes.POINTER(_GeorefReport)]),
        "ct_georef_residuals": (i, [ctypes.c_char_p, ctypes.POINTER(_GeorefResidual), sz, psz]),
    }
    for name, (restype, argtypes) in signatures.items():
        function = getattr(lib, name)
        function.restype = restype
        function.argtypes = argtypes


def _lib():
    global _LIB
    if _LIB is None:
        lib = ctypes.CDLL(os.environ.get("CONTOUR_LIBRARY", "libcontour.so.0"))
        _declare(lib)
        if lib.ct_abi_version() != ABI_VERSION:
            raise ImportError(f"libcontour ABI {lib.ct_abi_version()}, this binding needs {ABI_VERSION}")
        _LIB = lib
    return _LIB


def _check(status):
    if status != OK:
        raise ContourError(status, _lib().ct_last_error().decode(errors="replace"))


def version():
    return _lib().ct_version().decode()


def _read_counted(call, item_type, convert):
    """Calls call(buffer, capacity, &count) twice: once for the count, once to fill."""
    count = ctypes.c_size_t(0)
    _check(call(None, 0, ctypes.byref(count)))
    buffer = (item_type * max(count.value, 1))()
    _check(call(buffer, count.value, ctypes.byref(count)))
    return [convert(buffer, k) for k in range(count.value)]


class Mesh:
    """A surface: absolute mine-grid vertices and outward triangles."""

    def __init__(self, handle):
        self._handle = handle

    @classmethod
    def load(cls, path):
        handle = ctypes.c_void_p()
        _check(_lib().ct_mesh_load(os.fsencode(path), ctypes.byref(handle)))
        return cls(handle)

    def close(self):
        if self._handle:
            _lib().ct_mesh_free(self._handle)
            self._handle = None

    __del__ = close

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def counts(self):
        vertices, triangles = ctypes.c_size_t(), ctypes.c_size_t()
        _check(_lib().ct_mesh_counts(self._handle, ctypes.byref(vertices), ctypes.byref(triangles)))
        return vertices.value, triangles.value

    def vertices(self):
        n, _ = self.counts()
        buffer = (ctypes.c_double * (3 * max(n, 1)))()
        _check(_lib().ct_mesh_vertices(self._handle, buffer, n))
        return [(buffer[3 * k], buffer[3 * k + 1], buffer[3 * k + 2]) for k in range(n)]

    def triangles(self):
        _, n = self.counts()
        buffer = (ctypes.c_uint32 * (3 * max(n, 1)))()
        _check(_lib().ct_mesh_triangles(self._handle, buffer, n))
        return [(buffer[3 * k], buffer[3 * k + 1], buffer[3 * k + 2]) for k in range(n)]

    def save(self, path):
        _check(_lib().ct_mesh_save(self._handle, os.fsencode(path)))


def georef_residuals(description):
    """Fits a SKETCH.json description's placement (text) without lines or a model:
    [{"index", "in_plane", "off_plane"}, ...], one per control point in order, metres
    (index -1: a scale placement's surveyed reference)."""
    text = description.encode()

    def convert(buffer, k):
        r = buffer[k]
        return {"index": r.index, "in_plane": r.in_plane, "off_plane": r.off_plane}
    return _read_counted(lambda b, c, n: _lib().ct_georef_residuals(text, b, c, n), _GeorefResidual, convert)


def _vectorize_options(crop, corners):
    options = _VectorizeOptions()
    _check(_lib().ct_vectorize_options_init(ctypes.byref(options)))
    if crop is not None and corners is not None:
        raise ValueError("give crop or corners, not both")
    if crop is not None:
        options.crop = 1
        options.crop_x, options.crop_y, options.crop_width, options.crop_height = crop
    if corners is not None:
        options.crop = 2
        for k, value in enumerate(c for corner in corners for c in corner):
            options.corners[k] = value
    return options


class Sketch:
    """2D lines in image pixels (x right, y down): vectorized from a photo, or given."""

    def __init__(self, handle=None):
        if handle is None:
            handle = ctypes.c_void_p()
            _check(_lib().ct_sketch_create(ctypes.byref(handle)))
        self._handle = handle

    @classmethod
    def vectorize(cls, pixels, width, height, stride=None, pixel_format=PIXELS_GRAY8, crop=None, corners=None):
        """pixels: bytes of `height` rows, `stride` bytes apart. crop: (x, y, w, h); corners: four (x, y)."""
        stride = stride if stride is not None else width * _CHANNELS.get(pixel_format, 1)
        handle = ctypes.c_void_p()
        options = _vectorize_options(crop, corners)
        _check(_lib().ct_vectorize(bytes(pixels), width, height, stride, pixel_format, ctypes.byref(options),
                                   ctypes.byref(handle)))
        return cls(handle)

    @classmethod
    def vectorize_file(cls, path, crop=None, corners=None):
        handle = ctypes.c_void_p()
        options = _vectorize_options(crop, corners)
        _check(_lib().ct_vectorize_file(os.fsencode(path), ctypes.byref(options), ctypes.byref(handle)))
        return cls(handle)

    def close(self):
        if getattr(self, "_handle", None):
            _lib().ct_sketch_free(self._handle)
            self._handle = None

    __del__ = close

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def add_line(self, line_id, points):
        flat = [float(c) for p in points for c in p]
        if len(flat) != 2 * len(points):
            raise ValueError("every point needs two coordinates")
        buffer = (ctypes.c_double * max(len(flat), 1))(*flat)
        _check(_lib().ct_sketch_add_line(self._handle, line_id, buffer, len(points), 0))

    def lines(self):
        """[(id, [(x, y), ...]), ...]; a closed line ends where it starts."""
        lib, count = _lib(), ctypes.c_size_t()
        _check(lib.ct_sketch_line_count(self._handle, ctypes.byref(count)))
        out = []
        for index in range(count.value):
            line_id, n = ctypes.c_int64(), ctypes.c_size_t()
            _check(lib.ct_sketch_line(self._handle, index, ctypes.byref(line_id), None, 0, ctypes.byref(n)))
            buffer = (ctypes.c_double * (2 * max(n.value, 1)))()
            _check(lib.ct_sketch_line(self._handle, index, ctypes.byref(line_id), buffer, n.value, ctypes.byref(n)))
            out.append((line_id.value, [(buffer[2 * k], buffer[2 * k + 1]) for k in range(n.value)]))
        return out

    def text_regions(self):
        """The lettering ct_vectorize flagged: four (x, y) corners a box."""
        lib, count = _lib(), ctypes.c_size_t()
        _check(lib.ct_sketch_text_regions(self._handle, None, 0, ctypes.byref(count)))
        buffer = (ctypes.c_double * (8 * max(count.value, 1)))()
        _check(lib.ct_sketch_text_regions(self._handle, buffer, count.value, ctypes.byref(count)))
        return [[(buffer[8 * r + 2 * c], buffer[8 * r + 2 * c + 1]) for c in range(4)] for r in range(count.value)]


class Model:
    """Polylines, pins and the orebody model built from them (ct_model)."""

    def __init__(self, normal_method=NORMALS_IMPROVED, surface=SURFACE_CLOSED_BODY, crossing_tolerance=0.0,
                 cell_size=0.0, cell_fraction=1.0 / 150.0, simplify_error_fraction=0.25, threads=0):
        options = _ModelOptions()
        _check(_lib().ct_model_options_init(ctypes.byref(options)))
        options.normal_method, options.surface = normal_method, surface
        options.crossing_tolerance, options.cell_size = crossing_tolerance, cell_size
        options.cell_fraction, options.simplify_error_fraction = cell_fraction, simplify_error_fraction
        options.threads = threads
        self._handle = ctypes.c_void_p()
        _check(_lib().ct_model_create(ctypes.byref(options), ctypes.byref(self._handle)))

    def close(self):
        if getattr(self, "_handle", None):
            _lib().ct_model_free(self._handle)
            self._handle = None

    __del__ = close

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def add_polyline(self, polyline_id, points, closed=False):
        flat = [float(c) for p in points for c in p]
        if len(flat) != 3 * len(points):
            raise ValueError("every point needs three coordinates")
        buffer = (ctypes.c_double * max(len(flat), 1))(*flat)
        _check(_lib().ct_model_add_polyline(self._handle, polyline_id, buffer, len(points), 0, 1 if closed else 0))

    def polylines(self):
        """[(id, closed, [(x, y, z), ...]), ...] in the order they were added."""
        lib, result = _lib(), []
        for index in range(len(self)):
            line_id, closed, n = ctypes.c_int64(), ctypes.c_int(), ctypes.c_size_t()
            _check(lib.ct_model_polyline(self._handle, index, ctypes.byref(line_id), ctypes.byref(closed), None, 0,
                                         ctypes.byref(n)))
            buffer = (ctypes.c_double * (3 * max(n.value, 1)))()
            _check(lib.ct_model_polyline(self._handle, index, None, None, buffer, n.value, ctypes.byref(n)))
            result.append((line_id.value, bool(closed.value),
                           [(buffer[3 * k], buffer[3 * k + 1], buffer[3 * k + 2]) for k in range(n.value)]))
        return result

    def add_sketch(self, sketch, description):
        """Georeferences a Sketch with a SKETCH.json description (text) into the model; returns the report."""
        report = _GeorefReport()
        report.struct_size = ctypes.sizeof(_GeorefReport)
        _check(_lib().ct_model_add_sketch(self._handle, sketch._handle, description.encode(), ctypes.byref(report)))
        return {name: getattr(report, name) for name, _ in _GeorefReport._fields_ if name != "struct_size"}

    def remove_polyline(self, polyline_id):
        _check(_lib().ct_model_remove_polyline(self._handle, polyline_id))

    def __len__(self):
        count = ctypes.c_size_t()
        _check(_lib().ct_model_polyline_count(self._handle, ctypes.byref(count)))
        return count.value

    def add_polylines_csv(self, path):
        _check(_lib().ct_model_add_polylines_csv(self._handle, os.fsencode(path)))

    def pin(self, polyline_id, segment, normal):
        _check(_lib().ct_model_pin(self._handle, polyline_id, segment, *map(float, normal)))

    def unpin(self, polyline_id, segment):
        _check(_lib().ct_model_unpin(self._handle, polyline_id, segment))

    def add_pins_csv(self, path):
        _check(_lib().ct_model_add_pins_csv(self._handle, os.fsencode(path)))

    def update(self, progress=None):
        """Estimates normals again and updates the surface, solving only what changed (stats() says
        what it did). progress(stage, fraction) returning False cancels (ContourError with code
        ECANCELLED); an exception in it cancels too and is re-raised."""
        raised = []

        def trampoline(_user, stage, fraction):
            try:
                return 1 if progress(stage.decode(), fraction) is not False else 0
            except BaseException as error:  # noqa: BLE001 - carried across the C call and re-raised
                raised.append(error)
                return 0

        callback = _PROGRESS(trampoline) if progress else _PROGRESS()
        status = _lib().ct_model_update(self._handle, callback, None)
        if raised:
            raise raised[0]
        _check(status)

    def stats(self):
        stats = _ModelStats()
        stats.struct_size = ctypes.sizeof(_ModelStats)
        _check(_lib().ct_model_stats_get(self._handle, ctypes.byref(stats)))
        return {name: getattr(stats, name) for name, _ in _ModelStats._fields_ if name != "struct_size"}

    def vertex_normals(self, polyline_id):
        lib = _lib()
        count = ctypes.c_size_t(0)
        _check(lib.ct_model_vertex_normals(self._handle, polyline_id, None, 0, ctypes.byref(count)))
        buffer = (ctypes.c_double * (3 * max(count.value, 1)))()
        _check(lib.ct_model_vertex_normals(self._handle, polyline_id, buffer, count.value, ctypes.byref(count)))
        return [(buffer[3 * k], buffer[3 * k + 1], buffer[3 * k + 2]) for k in range(count.value)]

    def write_normals_csv(self, path):
        _check(_lib().ct_model_write_normals_csv(self._handle, os.fsencode(path)))

    def nodes(self):
        def convert(buffer, k):
            n = buffer[k]
            return {"position": (n.x, n.y, n.z), "normal": (n.nx, n.ny, n.nz), "reliability": n.reliability,
                    "degree": n.degree, "has_pinned_neighbour": bool(n.has_pinned_neighbour)}
        return _read_counted(lambda b, c, n: _lib().ct_model_nodes(self._handle, b, c, n), _Node, convert)

    def suggested_pins(self):
        def convert(buffer, k):
            s = buffer[k]
            return {"polyline_id": s.polyline_id, "segment": s.segment, "normal": (s.nx, s.ny, s.nz),
                    "settled_length": s.settled_length, "score": s.score}
        return _read_counted(lambda b, c, n: _lib().ct_model_suggested_pins(self._handle, b, c, n), _PinSuggestion,
                             convert)

    def values(self, points):
        """The implicit function at [(x, y, z), ...]: metres, < 0 inside, > 0 outside."""
        flat = [float(c) for p in points for c in p]
        if len(flat) != 3 * len(points):
            raise ValueError("every point needs three coordinates")
        buffer = (ctypes.c_double * max(len(flat), 1))(*flat)
        out = (ctypes.c_double * max(len(points), 1))()
        _check(_lib().ct_model_values(self._handle, buffer, len(points), 0, out))
        return list(out[:len(points)])

    def mesh(self):
        handle = ctypes.c_void_p()
        _check(_lib().ct_model_mesh(self._handle, ctypes.byref(handle)))
        return Mesh(handle)
