// One X display connection for every offscreen window of the process. An X server resets when its last
// client disconnects and refuses connections meanwhile; with a window per connection, closing the last
// window and opening the next (a new renderer) could land in that gap. This connection stays open.
#include "viz/x_display.h"

#include <X11/Xlib.h>

namespace agewalk {

void* x_display() {
  static Display* const display = XOpenDisplay(nullptr);
  return display;
}

}  // namespace agewalk
