"""Buffer objects, client arrays and occlusion queries: what the Mesa scenes cannot compare.

Addresses (glMapBuffer, glGetPointerv on client memory), PyOpenGL's argument and return forms,
Python errors for malformed arguments, and vertices read from buffers at draw time (through
feedback, whose window coordinates follow from the spec's viewport transform).
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.pyopengl.arrays.vbo import VBO

# A 4x4 viewport: object (x, y) with identity matrices lands at window ((x + 1) * 2, (y + 1) * 2).
VIEWPORT = 4


def _bound_buffer(data: np.ndarray, target: int = gl.GL_ARRAY_BUFFER) -> int:
    name = int(gl.glGenBuffers(1))
    gl.glBindBuffer(target, name)
    gl.glBufferData(target, data.nbytes, data, gl.GL_STATIC_DRAW)
    return name


def _feedback_points(draw) -> np.ndarray:
    """The window (x, y) of each point ``draw`` emits, via GL_FEEDBACK / GL_2D."""
    gl.glViewport(0, 0, VIEWPORT, VIEWPORT)
    gl.glFeedbackBuffer(64, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    records = gl.glRenderMode(gl.GL_RENDER)  # PyOpenGL's parsed records: (token, vertex)
    assert all(token == gl.GL_POINT_TOKEN for token, _ in records)
    return np.array([vertex.vertex for _, vertex in records]).reshape(-1, 2)


def _window(xy) -> np.ndarray:
    return (np.asarray(xy, dtype=np.float64) + 1.0) * (VIEWPORT / 2)


# --- buffer objects ------------------------------------------------------------------------------

def test_mapped_memory_is_the_buffer():
    _bound_buffer(np.arange(4, dtype=np.float32))
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    assert isinstance(address, int) and address
    assert gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER) == address
    mapped = (ctypes.c_float * 4).from_address(address)
    assert list(mapped) == [0.0, 1.0, 2.0, 3.0]  # reads see the buffer
    mapped[2] = 42.0
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER) == gl.GL_TRUE
    assert gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER) is None
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16).view(np.float32).tolist() == [0, 1, 42, 3]
    # Mapped again, the bytes are where they were (the store only moves on glBufferData).
    assert gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY) == address


def test_pyopengl_argument_and_return_forms():
    one, three = gl.glGenBuffers(1), gl.glGenBuffers(3)
    assert isinstance(one, np.uint32) and isinstance(three, np.ndarray) and three.dtype == np.uint32
    assert len({int(one), *map(int, three)}) == 4
    assert gl.glGenQueries(1).shape == (1,)  # PyOpenGL returns an array for queries, even for one
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, one)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.array([1, 2, 3, 4], np.uint8), gl.GL_DYNAMIC_DRAW)  # short form
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 1, np.array([9, 8], np.uint8))  # short form
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4).tolist() == [1, 9, 8, 4]
    size = gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE)
    assert isinstance(size, np.int32) and size == 4
    gl.glDeleteBuffers([int(one)])  # PyOpenGL also takes the names alone
    assert not gl.glIsBuffer(one)


def test_bad_calls_raise_glerror_and_change_nothing():
    _bound_buffer(np.zeros(4, np.float32))
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 12, 8, np.zeros(2, np.float32))
    assert caught.value.err == gl.GL_INVALID_VALUE
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glBindBuffer(gl.GL_TEXTURE_2D, 1)
    assert caught.value.err == gl.GL_INVALID_ENUM
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16).tolist() == [0] * 16


def test_malformed_arguments_are_python_errors_naming_the_call():
    _bound_buffer(np.zeros(4, np.float32))
    with pytest.raises(ValueError, match="glBufferData"):
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 64, np.zeros(2, np.float32), gl.GL_STATIC_DRAW)
    with pytest.raises(TypeError, match="glVertexPointer"):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros(9, np.float32))  # an array while a buffer is bound
    with pytest.raises(TypeError, match="glBufferData"):
        gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, "data", gl.GL_STATIC_DRAW)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    with pytest.raises(TypeError, match="glColorPointer"):
        gl.glColorPointer(4, gl.GL_FLOAT, 0, 1234)  # an address without a buffer: nothing to read


def test_arrays_read_the_buffer_when_drawing():
    _bound_buffer(np.array([[0.0, 0.0], [0.5, -0.5]], np.float32))
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, None)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, np.array([-0.5, 0.5], np.float32))  # after the pointer call
    points = _feedback_points(lambda: gl.glDrawArrays(gl.GL_POINTS, 0, 2))
    np.testing.assert_allclose(points, _window([[0.0, 0.0], [-0.5, 0.5]]))


@pytest.mark.parametrize("offset", [8, ctypes.c_void_p(8), "vbo"])
def test_offsets_as_pyopengl_passes_them(offset):
    data = np.array([[9.0, 9.0], [0.5, 0.0], [0.0, 0.5]], np.float32)
    if offset == "vbo":
        vbo = VBO(data)
        vbo.bind()
        offset = vbo + 8
    else:
        _bound_buffer(data)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, offset)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) == 8
    points = _feedback_points(lambda: gl.glDrawArrays(gl.GL_POINTS, 0, 2))
    np.testing.assert_allclose(points, _window([[0.5, 0.0], [0.0, 0.5]]))


def test_draw_elements_from_an_element_buffer_and_multi_draw():
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array([[-0.5, 0], [0, 0], [0.5, 0], [0, 0.5]], np.float32))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    _bound_buffer(np.array([3, 0, 2, 1], np.uint16), gl.GL_ELEMENT_ARRAY_BUFFER)
    points = _feedback_points(lambda: gl.glDrawElements(gl.GL_POINTS, 2, gl.GL_UNSIGNED_SHORT, 4))
    np.testing.assert_allclose(points, _window([[0.5, 0.0], [0.0, 0.0]]))
    points = _feedback_points(lambda: gl.glMultiDrawElements(
        gl.GL_POINTS, [1, 2], gl.GL_UNSIGNED_SHORT, (ctypes.c_void_p * 2)(6, 0), 2))
    np.testing.assert_allclose(points, _window([[0.0, 0.0], [0.0, 0.5], [-0.5, 0.0]]))
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    points = _feedback_points(lambda: gl.glMultiDrawElements(
        gl.GL_POINTS, [1, 1], gl.GL_UNSIGNED_BYTE, [np.array([2], np.uint8), np.array([3], np.uint8)], 2))
    np.testing.assert_allclose(points, _window([[0.5, 0.0], [0.0, 0.5]]))
    points = _feedback_points(lambda: gl.glMultiDrawArrays(gl.GL_POINTS, [3, 0], [1, 2], 2))
    np.testing.assert_allclose(points, _window([[0.0, 0.5], [-0.5, 0.0], [0.0, 0.0]]))
    with pytest.raises(ValueError, match="glDrawElements"):
        gl.glDrawElements(gl.GL_POINTS, 4, gl.GL_UNSIGNED_INT, np.zeros(2, np.uint32))


# --- client arrays -------------------------------------------------------------------------------

def test_get_pointer_is_the_arrays_memory():
    data = np.zeros(12, np.float32)
    gl.glNormalPointer(gl.GL_FLOAT, 0, data)
    pointer = gl.glGetPointerv(gl.GL_NORMAL_ARRAY_POINTER)
    assert isinstance(pointer, np.uint64) and int(pointer) == data.ctypes.data
    assert gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER) == 0
    values = (ctypes.c_float * 3)(1.0, 2.0, 3.0)  # a ctypes array is read in place too
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, values)
    assert int(gl.glGetPointerv(gl.GL_FOG_COORD_ARRAY_POINTER)) == ctypes.addressof(values)


def test_client_attrib_restores_pointers_not_later_writes(ctx):
    data = np.array([[0.25, 0.25]], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, data)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros(3, np.float32))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glClientActiveTexture(gl.GL_TEXTURE2)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, np.zeros(2, np.float32))
    gl.glPopClientAttrib()
    assert gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE) == 2 and not gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    assert gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE) == gl.GL_TEXTURE0
    assert int(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)) == data.ctypes.data
    gl.glClientActiveTexture(gl.GL_TEXTURE2)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_SIZE) == 4  # unit 2's array was restored too
    assert ctx.arrays.texcoords[2].client_data is None


def test_texture_coordinate_arrays_are_per_unit():
    gl.glClientActiveTexture(gl.GL_TEXTURE1)
    gl.glTexCoordPointer(2, gl.GL_SHORT, 4, np.zeros(4, np.int16))
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    assert gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glClientActiveTexture(gl.GL_TEXTURE0)
    assert not gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_SIZE) == 4
    assert gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_TYPE) == gl.GL_FLOAT


def test_deleted_buffer_unbinds_from_arrays():
    name = _bound_buffer(np.zeros(8, np.float32))
    gl.glColorPointer(4, gl.GL_FLOAT, 0, 16)
    gl.glDeleteBuffers(1, [name])
    assert gl.glGetIntegerv(gl.GL_COLOR_ARRAY_BUFFER_BINDING) == 0
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == 0
    assert gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER) == 16  # the offset stays, as in Mesa


# --- occlusion queries ---------------------------------------------------------------------------

def test_samples_accumulate_over_draws_and_restart_on_begin(ctx):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, ctx.width, 0, ctx.height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    (name,) = gl.glGenQueries(1)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    gl.glRectf(0, 0, 10, 10)
    gl.glRectf(20, 20, 25, 30)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetQueryObjectuiv(name, gl.GL_QUERY_RESULT) == 100 + 50
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetQueryObjectiv(name, gl.GL_QUERY_RESULT) == 0


def test_deleting_the_active_query_ends_it():
    (name,) = gl.glGenQueries(1)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    gl.glDeleteQueries(1, [name])
    assert gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY) == 0
    assert not gl.glIsQuery(name)


def test_buffer_data_through_ctypes_pointers_reads_size_bytes_at_the_address():
    """PyOpenGL's idiom glBufferData(target, size, ArrayDatatype.voidDataPointer(a), usage), and
    POINTER(T) / c_void_p for glBufferSubData and glGetBufferSubData, read and write as C would."""
    import ctypes

    fixedgl.make_current(fixedgl.Context(8, 8))
    values = np.arange(12, dtype=np.float32)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(gl.glGenBuffers(1)))
    gl.glBufferData(gl.GL_ARRAY_BUFFER, values.nbytes, values.ctypes.data_as(ctypes.c_void_p),
                    gl.GL_STATIC_DRAW)
    replacement = (ctypes.c_float * 2)(7, 8)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, 8, ctypes.cast(replacement, ctypes.POINTER(ctypes.c_float)))
    out = np.zeros(4, np.float32)
    gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16, out.ctypes.data_as(ctypes.c_void_p))
    assert out.tolist() == [0, 1, 7, 8]
    with pytest.raises(TypeError):
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4, ctypes.c_void_p(None))  # a null pointer


def test_multi_draw_elements_takes_an_array_of_index_pointers():
    """The C form PyOpenGL passes: indices is an array of addresses (numpy uintp, c_void_p)."""
    fixedgl.make_current(fixedgl.Context(8, 8))
    vertices = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    first, second = np.array([0, 1, 2], np.uint8), np.array([2, 3], np.uint8)

    def points(indices) -> np.ndarray:
        return _feedback_points(lambda: gl.glMultiDrawElements(gl.GL_POINTS, np.array([3, 2], np.int32),
                                                               gl.GL_UNSIGNED_BYTE, indices, 2))

    expected = points([first, second])
    assert len(expected) == 5
    assert np.array_equal(points(np.array([first.ctypes.data, second.ctypes.data], np.uintp)), expected)
    assert np.array_equal(points((ctypes.c_void_p * 2)(first.ctypes.data, second.ctypes.data)), expected)


def test_call_lists_reads_bytes_as_names_of_the_given_type():
    fixedgl.make_current(fixedgl.Context(8, 8))
    base = gl.glGenLists(3)
    for k in range(3):
        gl.glNewList(base + k, gl.GL_COMPILE)
        gl.glColor3f(0.25 * (k + 1), 0.0, 0.0)
        gl.glEndList()
    gl.glListBase(base - 65)
    gl.glCallLists(2, gl.GL_BYTE, b"BC")
    assert np.isclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR)[0], 0.75)
    gl.glCallLists(1, gl.GL_UNSIGNED_SHORT, np.array([66], np.uint16).tobytes())
    assert np.isclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR)[0], 0.5)
