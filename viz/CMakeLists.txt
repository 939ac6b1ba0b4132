# viz: VTK scenes and charts, offscreen rendering and video export (OpenCV). No Qt.
# Filled by the visualisation issue; the engine and analysis layers build without it.
