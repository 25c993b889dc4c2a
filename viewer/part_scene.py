"""The part-mesh scene: one actor per part with its colour, visibility, highlight and name picking,
plus the distance-coloured overlay of input points."""

from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

from viewer.colors import DISTANCE_CMAP, HIGHLIGHT_EDGE
from viewer.view import View3D, as_polydata

OVERLAY = "__overlay__"


class _Outline:
    """The silhouette of one highlighted part as ``renderer``'s camera sees it: the edges between a triangle that
    faces the camera and one that faces away.

    Which triangles share an edge is worked out once per triangulation (a number edit moves the points and keeps
    the triangles); which side each triangle faces, on each change of the camera or the points. VTK's silhouette
    filter rebuilt its edge table whenever the camera was touched, every frame: 15 ms of CPU per frame for the
    armchair's 20,028-triangle armrest, against about 7 ms here (the faces' sides, the lines and drawing them)."""

    def __init__(self, renderer) -> None:
        self.renderer = renderer
        self.lines = pv.PolyData()
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(self.lines)
        mapper.SetResolveCoincidentTopologyToPolygonOffset()
        self.actor = vtkActor()
        self.actor.SetMapper(mapper)
        self.actor.SetPickable(False)
        prop = self.actor.GetProperty()
        prop.SetColor(*HIGHLIGHT_EDGE)
        prop.SetLineWidth(3.0)
        prop.LightingOff()
        self._mesh: pv.PolyData | None = None
        self._topology: tuple | None = None  # the triangulation the edge table is for
        self._faces = np.zeros((0, 3), dtype=np.int64)
        self._edges = np.zeros((0, 2), dtype=np.int64)  # vertex pairs of the edges two triangles share
        self._sides = np.zeros((0, 2), dtype=np.int64)  # the two triangles of each
        self._drawn: tuple | None = None  # what the lines were drawn for

    def show(self, mesh: pv.PolyData, visible: bool) -> None:
        self._mesh = mesh
        self.actor.SetVisibility(visible)
        self.update()

    def update(self) -> None:
        """Draw the silhouette again if the camera or the part moved since it was drawn."""
        mesh = self._mesh
        if mesh is None or not self.actor.GetVisibility():
            return
        camera = self.renderer.GetActiveCamera()
        parallel = bool(camera.GetParallelProjection())
        eye = camera.GetDirectionOfProjection() if parallel else camera.GetPosition()
        topology = (mesh.__this__, mesh.GetPolys().GetMTime())
        state = (topology, mesh.GetPoints().GetMTime(), parallel, eye)
        if state == self._drawn:
            return
        if topology != self._topology:
            self._index(mesh)
            self._topology = topology
        points = np.asarray(mesh.points, dtype=float)
        corners = points[self._faces]
        normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        toward = -np.asarray(eye) if parallel else np.asarray(eye) - corners[:, 0]
        front = np.einsum("ij,ij->i", normals, np.broadcast_to(toward, normals.shape)) > 0
        edges = self._edges[front[self._sides[:, 0]] != front[self._sides[:, 1]]]
        self.lines.SetPoints(mesh.GetPoints())
        self.lines.lines = np.column_stack([np.full(len(edges), 2), edges]).ravel()
        self._drawn = state

    def _index(self, mesh: pv.PolyData) -> None:
        faces = np.asarray(mesh.regular_faces, dtype=np.int64)
        pairs = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
        owner = np.tile(np.arange(len(faces)), 3)
        codes = pairs[:, 0] * max(mesh.n_points, 1) + pairs[:, 1]  # one number per vertex pair
        order = np.argsort(codes, kind="stable")
        keys = codes[order]
        shared = np.nonzero(keys[1:] == keys[:-1])[0]
        self._faces = faces
        self._edges = pairs[order[shared]]
        self._sides = np.column_stack([owner[order[shared]], owner[order[shared + 1]]])


class PartScene(View3D):
    """Shows ``{name: (vertices, faces)}``; emits ``actor_clicked(name)`` when a part is clicked."""

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self._actors: dict[str, pv.Actor] = {}
        self._colors: dict[str, tuple[float, float, float]] = {}
        self._hidden: set[str] = set()
        self._highlighted: set[str] = set()
        self._overlay: pv.Actor | None = None
        self._meshes: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._outlines: dict[str, _Outline] = {}
        self._rebuilt = 0

    @property
    def part_names(self) -> list[str]:
        return list(self._actors)

    def actor(self, name: str) -> pv.Actor:
        return self._actors[name]

    def set_parts(self, parts: dict[str, tuple[np.ndarray, np.ndarray]],
                  colors: dict[str, tuple[float, float, float]], render: bool = True) -> None:
        """Show exactly ``parts``: unchanged meshes keep their actors, changed ones get new geometry.

        The camera is left as it is: framing is the view pair's (``app.views``), over what both views show.
        """
        parts = {n: (v, f) for n, (v, f) in parts.items() if len(f)}
        self._rebuilt = 0
        for name in [n for n in self._actors if n not in parts]:
            self.remove_actor(self._actors.pop(name), render=False)
            self._meshes.pop(name, None)
            if name in self._outlines:
                self.renderer.RemoveActor(self._outlines.pop(name).actor)
        self.clear_pickable()
        touched = []  # new or rebuilt actors: the others keep their style (visibility, highlight, outline)
        for name, (vertices, faces) in parts.items():
            color = colors.get(name, (0.8, 0.8, 0.8))
            old = self._meshes.get(name)
            if old is None or not (np.array_equal(old[0], vertices) and np.array_equal(old[1], faces)):
                if name in self._actors and np.array_equal(old[1], faces):
                    # The same triangles moved (a number edited): new points into the existing polydata.
                    self._actors[name].mapper.dataset.points = np.asarray(vertices, dtype=np.float32)
                elif name in self._actors:
                    self._actors[name].mapper.dataset = as_polydata(vertices, faces)
                else:
                    mesh = as_polydata(vertices, faces)
                    self._actors[name] = self.add_mesh(mesh, color=color, smooth_shading=False, name=f"part:{name}",
                                                       render=False, reset_camera=False, pickable=True)
                self._meshes[name] = (vertices, faces)
                self._rebuilt += 1
                touched.append(name)
            if self._colors.get(name) != color:
                self._actors[name].prop.color = color
            self._colors[name] = color
            self.register_pickable(self._actors[name], name)
        self._hidden &= set(self._actors)
        self._highlighted &= set(self._actors)
        for name in touched:
            self._style(name)
        if render:
            self.render()

    def render_quick(self) -> None:
        self._update_outlines()  # before the frame decides what changed since the last one
        super().render_quick()

    def _on_render_start(self) -> None:
        self._update_outlines()
        super()._on_render_start()

    def _update_outlines(self) -> None:
        for outline in self._outlines.values():  # they follow the camera
            outline.update()

    def updated_parts(self) -> int:
        """How many part meshes the last :meth:`set_parts` (re)built — unchanged ones are reused."""
        return self._rebuilt

    def set_color(self, name: str, color: tuple[float, float, float]) -> None:
        self._colors[name] = color
        if name in self._actors:
            self._actors[name].prop.color = color
            self.render()

    def set_visible(self, name: str, visible: bool, render: bool = True) -> None:
        (self._hidden.discard if visible else self._hidden.add)(name)
        if name in self._actors:
            self._style(name)
            if render:
                self.render()

    def visible_parts(self) -> list[str]:
        return [n for n in self._actors if n not in self._hidden]

    def highlight(self, names: list[str], render: bool = True) -> None:
        """Outline ``names`` (edges drawn in the highlight colour); an empty list clears it.

        The frame is a quick one (``render_quick``): the parts whose highlight changed are left out of the kept
        image it draws, so the first edit of the part the caret moved into finds an image without it (on the
        armchair, one whole frame less on that edit's path)."""
        old, self._highlighted = self._highlighted, set(names) & set(self._actors)
        changed = old ^ self._highlighted
        for name in changed:
            self._style(name)
        if render and changed:
            self.render_quick()

    @property
    def highlighted(self) -> set[str]:
        return set(self._highlighted)

    def _style(self, name: str) -> None:
        actor = self._actors[name]
        visible = name not in self._hidden
        actor.SetVisibility(visible)
        lit = name in self._highlighted
        actor.prop.ambient = 0.3 if lit else 0.0
        # An outline, not wireframe edges: edges would paint thin, dense parts solid yellow and hide
        # their colour. The silhouette follows the mesh and this view's camera.
        outline = self._outlines.get(name)
        if lit and outline is None:
            outline = self._outlines[name] = _Outline(self.renderer)
            self.renderer.AddActor(outline.actor)
        if outline is not None:
            if lit:
                outline.show(actor.mapper.dataset, visible)
            else:
                self.renderer.RemoveActor(self._outlines.pop(name).actor)

    # overlay
    def set_overlay(self, points: np.ndarray, distances: np.ndarray, clim: tuple[float, float]) -> None:
        """Input points coloured by their distance to the reconstructed surface, with a colour bar."""
        self.clear_overlay(render=False)
        cloud = pv.PolyData(np.asarray(points, dtype=np.float32))
        cloud["distance"] = np.asarray(distances, dtype=np.float32)
        self._overlay = self.add_mesh(cloud, scalars="distance", cmap=DISTANCE_CMAP, clim=clim, point_size=3,
                                      render_points_as_spheres=False, name=OVERLAY, render=False, reset_camera=False,
                                      pickable=False, scalar_bar_args={"title": "distance", "color": "white",
                                                                       "vertical": True, "position_x": 0.8,
                                                                       "position_y": 0.1, "height": 0.8,
                                                                       "width": 0.06, "fmt": "%.1e",
                                                                       "title_font_size": 14,
                                                                       "label_font_size": 12})
        self.render()

    def clear_overlay(self, render: bool = True) -> None:
        if self._overlay is not None:
            self.remove_actor(self._overlay, render=False)
            self._overlay = None
            for title in list(self.scalar_bars.keys()):
                self.remove_scalar_bar(title, render=False)
        if render:
            self.render()

    @property
    def has_overlay(self) -> bool:
        return self._overlay is not None
