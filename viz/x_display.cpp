// One X display connection per thread for every offscreen window. An X server resets when its last
// client disconnects and refuses connections meanwhile; with a window per connection, closing the last
// window and opening the next (a new renderer) could land in that gap. This connection stays open.
// Per thread, because Xlib connections are not shared safely between threads (a video export runs on
// a thread of its own in the desktop app).
#include "viz/x_display.h"

#include <X11/Xlib.h>

namespace agewalk {

void* x_display() {
  static thread_local Display* const display = XOpenDisplay(nullptr);
  return display;
}

}  // namespace agewalk
