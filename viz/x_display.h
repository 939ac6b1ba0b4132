// The process's shared X display connection for offscreen VTK windows (nullptr without an X server:
// VTK then reports it).
#pragma once

namespace agewalk {

void* x_display();

}  // namespace agewalk
