"""Pictures: a PNG of the size asked through the headless renderer, or, in a build without
it, an error that names the feature."""

from __future__ import annotations

import struct

import linesail
import pytest


def _png_size(data: bytes):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


@pytest.mark.skipif(not linesail.has_renderer(), reason="built without the renderer")
def test_render_gives_a_png_of_the_size_asked():
    run = linesail.run("f111")
    assert _png_size(run.render(0.1, size=(640, 360))) == (640, 360)
    assert _png_size(run.render([0.05, 0.1, 0.15], size=(300, 200))) == (300, 200)
    shown = run._repr_png_()
    assert _png_size(shown) == (1200, 675)
    with pytest.raises(linesail.CaseError, match="px"):
        run.render(0.1, size=(10, 10))


@pytest.mark.skipif(linesail.has_renderer(), reason="built with the renderer")
def test_without_the_renderer_render_names_the_feature():
    run = linesail.run("ground")
    with pytest.raises(linesail.RenderError) as e:
        run.render(0.01)
    assert "render" in str(e.value) and "--features render" in str(e.value)
    assert run._repr_png_() is None
