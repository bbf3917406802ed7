// The X unit tests' one X connection of their own, open from the first test to the last.
// VTK's X window opens its own connection and closes it in Finalize; with no other client an X
// server started without -noreset (Debian's xvfb-run) resets, and the next window's
// XOpenDisplay, made during the reset, gets null: VTK 9.1 and 9.3 then abort ("bad X server
// connection"). Held open, the server never runs out of clients. The suite's own Xvfb has
// -noreset (Testing/Support/vtkfx-xvfb.sh): this is for the binary run under any X server.
#include <gtest/gtest.h>

#include <cstdlib> // DISPLAY

#include <X11/Xlib.h> // last: its macros (None, Bool, Status) break gtest's headers

namespace
{
class HoldXServer : public ::testing::Environment
{
public:
  void SetUp() override
  {
    const char* display = std::getenv("DISPLAY");
    this->Connection = display && *display ? XOpenDisplay(nullptr) : nullptr;
  }
  void TearDown() override
  {
    if (this->Connection)
    {
      XCloseDisplay(this->Connection);
      this->Connection = nullptr;
    }
  }

private:
  Display* Connection = nullptr;
};

// gtest owns and deletes the environment
::testing::Environment* const Held = ::testing::AddGlobalTestEnvironment(new HoldXServer);
}
