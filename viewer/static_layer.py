"""An edit's frame draws only what the edit changed: the rest of the scene comes from an image of it (colour and
depth) kept from a frame with the same camera.

On a software renderer (Mesa's llvmpipe) a frame's cost goes with the triangles drawn, not the pixels: the
armchair's 76,616 triangles take 15-20 ms of CPU per frame, its one edited cube a fraction of a millisecond. So
when a frame is asked for after some props changed (:meth:`StaticLayer.frame`), the other props are drawn once
into an image of their own, and this frame and the following ones — as long as the camera, the window and every
prop in the image stay as they were — restore that image and draw only the rest on top, with the depth test
against the image's depth: the same pixels as drawing everything. Anything else (a moved camera, a changed prop
of the image, a hardware pick, FXAA, which works on the whole frame) draws the whole scene as usual.

Drawn every frame, never kept in the image: props whose data is made by a pipeline (whether it changed is only
known by running it) and 2D props (drawn over everything). A highlighted part's outline is data of its own that
follows the camera, and a moved camera draws the whole scene anyway. A scene with a
translucent prop in it is never split.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkDataSet
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLFramebufferObject, vtkOpenGLRenderWindow

GL_COLOR_BUFFER_BIT = 0x4000
GL_DEPTH_BUFFER_BIT = 0x0100
GL_NEAREST = 0x2600
GL_SCISSOR_TEST = 0x0C11
GL_READ_FRAMEBUFFER = 0x8CA8
GL_DRAW_FRAMEBUFFER = 0x8CA9
MAX_LIVE_SHARE = 0.5  # split a frame only when the props drawn live have at most this share of the triangles


def _key(prop: Any) -> str:
    return prop.__this__


def _cells(prop: Any) -> int:
    data = prop.GetMapper().GetInputDataObject(0, 0)
    return data.GetNumberOfCells() if isinstance(data, vtkDataSet) else 0


def _cacheable(prop: Any) -> bool:
    """An actor whose mapper draws a data set given to it (not a pipeline's output): its image can be kept."""
    if not isinstance(prop, vtkActor) or prop.GetMapper() is None:
        return False
    mapper = prop.GetMapper()
    return mapper.GetNumberOfInputConnections(0) == 0 or isinstance(mapper.GetInputAlgorithm(), vtkTrivialProducer)


def _signature(prop: Any) -> tuple:
    """What the actor's pixels depend on besides the camera: its own, its mapper's and its data's modification
    times (a property, a colour map, moved points all count) and its visibility."""
    mapper = prop.GetMapper()
    data = mapper.GetInputDataObject(0, 0) if mapper is not None else None
    return (prop.GetMTime(), prop.GetVisibility(), mapper.GetMTime() if mapper is not None else 0,
            data.GetMTime() if data is not None else 0)


class StaticLayer:
    """Keeps the image of ``renderer``'s unchanged props and draws only the changed ones over it (see the module).

    The view calls :meth:`begin` from the renderer's start (after its clipping range is set) and :meth:`end` from
    its end, and draws a frame that follows a change with :meth:`frame`."""

    def __init__(self, renderer: vtkRenderer, window: vtkOpenGLRenderWindow) -> None:
        self.renderer, self.window = renderer, window
        self._fbo: vtkOpenGLFramebufferObject | None = None
        self._image: dict[str, tuple] = {}  # the props in the image -> their signatures when it was drawn
        self._scene: tuple | None = None  # camera, lights, window and renderer settings of the image
        self._last: dict[str, tuple] = {}  # the actors' signatures at the end of the last frame
        # The actors' data sets, held: VTK then hands back the same Python objects when asked for them, where
        # pyvista would build (and tear down) a wrapper of its own on every look-up, most of a check's time.
        self._data: dict[str, Any] = {}
        self._hidden: list[Any] = []  # the image's props, hidden while this frame draws the rest
        self._building = False
        self._checked = False  # the image was found valid for the frame being drawn: begin need not check again
        self.split_frames = 0  # frames drawn from the image plus the changed props (for tests and benchmarks)
        self.images_drawn = 0

    def _props(self) -> list[Any]:
        props = self.renderer.GetViewProps()
        return [props.GetItemAsObject(i) for i in range(props.GetNumberOfItems())]

    def _scene_key(self) -> tuple:
        camera, ren = self.renderer.GetActiveCamera(), self.renderer
        lights = ren.GetLights()
        return (camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(), camera.GetViewAngle(),
                camera.GetClippingRange(), camera.GetParallelProjection(), camera.GetParallelScale(),
                tuple(self.window.GetSize()), ren.GetViewport(), ren.GetBackground(), ren.GetUseFXAA(),
                ren.GetTwoSidedLighting(),
                tuple((light.GetSwitch(), light.GetIntensity(), light.GetDiffuseColor(), light.GetPosition(),
                       light.GetFocalPoint()) for light in (lights.GetItemAsObject(i)
                                                             for i in range(lights.GetNumberOfItems()))))

    def _image_valid(self, props: list[Any]) -> bool:
        if self._fbo is None or self._scene != self._scene_key():
            return False
        current = {_key(p): p for p in props}
        return all(k in current and _signature(current[k]) == sig for k, sig in self._image.items())

    # the frame after a change
    def frame(self, render: Callable[[], None]) -> None:
        """Draw a frame that may follow a change (``render()`` draws one): first, when the props that changed since
        the last frame are a small part of the scene and the image does not hold them as they are now, the image
        anew without them (kept from the renderer's end)."""
        self._checked = self._prepare(render)
        try:
            render()
        finally:
            self._checked = False

    def _prepare(self, render: Callable[[], None]) -> bool:
        """Draw the image anew when it should be; whether it was valid as it was."""
        props = [p for p in self._props() if p.GetVisibility()]
        if self._image_valid(props):
            return True
        cacheable = [p for p in props if _cacheable(p)]
        changed = [p for p in cacheable if self._last.get(_key(p)) != _signature(p)]
        kept = [p for p in cacheable if p not in changed]
        if not changed or not kept or any(p.HasTranslucentPolygonalGeometry() for p in props):
            return False
        live = [p for p in props if p not in kept]
        if sum(map(_cells, changed)) > MAX_LIVE_SHARE * sum(map(_cells, cacheable)):
            return False
        for prop in live:
            prop.SetVisibility(False)
        self._building = True
        self.images_drawn += 1
        try:
            render()
        finally:
            self._building = False
            for prop in live:
                prop.SetVisibility(True)
            self._image = {_key(p): _signature(p) for p in kept}
        return False

    # the renderer's start and end
    def begin(self) -> None:
        """Start of the renderer's frame: restore the image and hide its props when it is valid."""
        checked, self._checked = self._checked, False  # for this frame only
        if self._building or self.renderer.GetSelector() is not None:
            return
        props = self._props()
        if not (checked or self._image_valid(props)):
            return
        self._copy(to_frame=True)
        image = set(self._image)
        self._hidden = [p for p in props if _key(p) in image and p.GetVisibility()]
        for prop in self._hidden:
            prop.SetVisibility(False)
        self.renderer.SetPreserveColorBuffer(True)
        self.renderer.SetPreserveDepthBuffer(True)
        self.split_frames += 1

    def end(self) -> None:
        """End of the renderer's frame: keep the image when one was drawn, show the hidden props again."""
        if self._building:
            self._ensure_fbo()
            self._copy(to_frame=False)
            self._scene = self._scene_key()
        hidden, self._hidden = self._hidden, []
        if hidden:
            self.renderer.SetPreserveColorBuffer(False)
            self.renderer.SetPreserveDepthBuffer(False)
            for prop in hidden:
                prop.SetVisibility(True)
        actors = [p for p in self._props() if isinstance(p, vtkActor)]
        self._last = {_key(p): _signature(p) for p in actors}
        self._image.update({key: self._last[key] for key in map(_key, hidden)})  # showing them touched them
        self._data = {_key(p): p.GetMapper().GetInputDataObject(0, 0) for p in actors if p.GetMapper() is not None}

    def forget(self) -> None:
        """Drop the image (its GL resources with it): before the GL context goes."""
        if self._fbo is not None:
            self._fbo.ReleaseGraphicsResources(self.window)
        self._fbo, self._image, self._scene = None, {}, None

    # GL
    def _ensure_fbo(self) -> None:
        size = tuple(self.window.GetSize())
        if self._fbo is not None and tuple(self._fbo.GetLastSize()) == size:
            return
        self.forget()
        fbo = vtkOpenGLFramebufferObject()
        fbo.SetContext(self.window)
        state = self.window.GetState()
        state.PushFramebufferBindings()
        # the formats of VTK's own render framebuffer (RGBA8, 32-bit depth): a blit needs equal depth formats
        fbo.PopulateFramebuffer(size[0], size[1], True, 1, VTK_UNSIGNED_CHAR, True, 32, 0, False)
        state.PopFramebufferBindings()
        self._fbo = fbo

    def _copy(self, to_frame: bool) -> None:
        """Colour and depth from the image into the frame being drawn, or (``to_frame`` false) the other way."""
        frame, image = self.window.GetRenderFramebuffer(), self._fbo
        source, target = (image, frame) if to_frame else (frame, image)
        state = self.window.GetState()
        state.PushFramebufferBindings()
        scissor = state.GetEnumState(GL_SCISSOR_TEST)
        state.vtkglDisable(GL_SCISSOR_TEST)  # a blit is clipped by the scissor box (the last viewport drawn)
        source.Bind(GL_READ_FRAMEBUFFER)
        source.ActivateReadBuffer(0)
        target.Bind(GL_DRAW_FRAMEBUFFER)
        target.ActivateDrawBuffer(0)
        width, height = self.window.GetSize()
        extent = [0, width, 0, height]
        vtkOpenGLFramebufferObject.Blit(extent, extent, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST)
        if scissor:
            state.vtkglEnable(GL_SCISSOR_TEST)
        state.PopFramebufferBindings()
