#include "plot/gnuplot.hpp"

#include <cstdlib>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text_file.hpp"

namespace dem::io {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

void run_gnuplot(const std::filesystem::path& script_path, const std::string& body, const std::vector<GnuplotOutput>& outputs) {
  write_text_atomically(script_path, body);
  for (const auto& o : outputs) {
    AtomicPath out(o.path);
    const std::string setup = "set terminal " + o.terminal + "; set output '" + out.temp().string() + "'";
    const std::string cmd = "gnuplot -e " + quoted(setup) + " " + quoted(script_path.string()) + " 2>" +
                            quoted(script_path.string() + ".log");
    if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(out.temp()))
      throw std::runtime_error("gnuplot failed on " + script_path.string() + " (see " + script_path.string() + ".log)");
    out.commit();
  }
}

}  // namespace dem::io
