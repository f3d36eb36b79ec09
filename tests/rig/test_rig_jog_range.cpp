// `linefocus rig --emulate jog`: a target that is not a finite number or lies outside the axis's
// range is refused (exit 2) with the value as the user typed it and the range; the stage does not
// move. `--to 1e308` once named -9223372036854775808 counts, its overflowed conversion.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Jogged {
  int code = -1;
  std::string out, err;
};

/// global: rig options before the subcommand (--config).
Jogged jog(const std::string& args, const fs::path& dir, const std::string& global = "") {
  const std::string cmd = "cd '" + dir.string() + "' && '" + LF_LINEFOCUS_BIN + "' rig " + global +
                          " --emulate jog " + args + " > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"),
          slurp(dir / "err.txt")};
}

// The thesis rig's defaults: Z's safe range 1000000 -+ 45 mm at 1561 counts per mm.
const std::string kZRange = "the z_safe_range 929755..1070245 counts";

TEST(RigJogRange, OutOfRangeTargetsAreRefusedAsTyped) {
  const fs::path dir = fs::path(LF_BINARY_DIR) / "test-work" / "rig" / "jog_range";
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"z --to 1e308", "rig jog: z --to 1e308 is outside " + kZRange},
      {"z --to -1e6", "rig jog: z --to -1e6 is outside " + kZRange},
      {"z --to 2000000", "rig jog: z --to 2000000 is outside " + kZRange},
      {"z --to inf",
       "rig jog: z --to inf is not a finite number: give one that keeps z within " + kZRange},
      {"z --to nan", "rig jog: z --to nan is not a finite number"},
      {"z --to 1e309", "rig jog: z --to 1e309 is not a finite number"},
      {"z --to 1e308 --mm",
       "rig jog: z --to 1e308 mm is outside the z_safe_range 595.615..685.615 mm (929755..1070245 "
       "counts)"},
      {"z --by 1e308", "rig jog: z --by 1e308 from 1000000 counts would leave " + kZRange +
                           ": --by -70245..+70245 from here"},
      {"z --by -1e308 --mm", "--by -45.000..+45.000 mm from here"},
      {"z --by -inf", "rig jog: z --by -inf is not a finite number"},
      {"x --to 1e308", "rig jog: x --to 1e308 is outside the x limits"},
  };
  for (const Case& c : cases) {
    const Jogged r = jog(c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("9223372036854775808"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;  // nothing moved
  }
}

TEST(RigJogRange, TheRangesEndsAreInside) {
  const fs::path dir = fs::path(LF_BINARY_DIR) / "test-work" / "rig" / "jog_range_ends";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A narrow safe range around the emulated Z's start, so that its end is a short move away.
  std::ofstream(dir / "narrow.yaml") << "z_safe_range:\n  min_counts: 999990\n"
                                        "  max_counts: 1000010\n";
  const Jogged past = jog("z --to 1000010.6", dir, "--config narrow.yaml");
  EXPECT_EQ(past.code, 2) << past.err;
  EXPECT_NE(past.err.find("z --to 1000010.6 is outside the z_safe_range 999990..1000010 counts"),
            std::string::npos)
      << past.err;
  const Jogged edge = jog("z --to 1000010.4", dir, "--config narrow.yaml");
  EXPECT_EQ(edge.code, 0) << edge.err;
  EXPECT_NE(edge.out.find("z: 1000010 counts"), std::string::npos) << edge.out;
}

}  // namespace
