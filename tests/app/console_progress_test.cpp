// Progress lines carry scenario text (titles, names, file names) to the terminal: control bytes
// are escaped (issue 21), printable text and UTF-8 pass unchanged.
#include "app/console_progress.h"

#include <gtest/gtest.h>

#include <string>

namespace nvh {
namespace app_console_progress_test {

TEST(TerminalSafe, EscapesControlBytesOnly) {
  EXPECT_EQ(TerminalSafe("plain title: 1/3 octave, 20 uPa"), "plain title: 1/3 octave, 20 uPa");
  EXPECT_EQ(TerminalSafe("red \x1b[31mtext\x1b[0m"), "red \\x1b[31mtext\\x1b[0m");
  EXPECT_EQ(TerminalSafe("line\nnext\r\t\x7f"), "line\\x0anext\\x0d\\x09\\x7f");
  EXPECT_EQ(TerminalSafe("amplitude in \xc2\xb5m"), "amplitude in \xc2\xb5m");  // µm, UTF-8
  EXPECT_EQ(TerminalSafe(std::string("nul\0byte", 8)), "nul\\x00byte");
}

}  // namespace app_console_progress_test
}  // namespace nvh
