#include "plots/style.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace drumseg::plots::style {

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string plain(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string datum(double value) {
  if (!std::isfinite(value)) return "NaN";
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

std::string panel_label(size_t row, int column) {
  std::string letters;
  for (size_t n = row + 1; n > 0; n = (n - 1) / 26)
    letters.insert(letters.begin(), static_cast<char>('a' + (n - 1) % 26));
  static constexpr std::array<const char*, 10> kSubscripts{"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string sub;
  for (const char digit : (column > 0 ? std::to_string(column) : std::string()))
    sub += kSubscripts[static_cast<size_t>(digit - '0')];
  return "(" + letters + sub + ")";
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void require_increasing(const std::vector<double>& values, const std::string& what) {
  require(std::adjacent_find(values.begin(), values.end(), [](double a, double b) { return b <= a; }) == values.end(),
          what + " must be strictly increasing");
}

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void write_base(std::ostream& gp) {
  gp << "set border 31 lw 1.2\n"
     << "set tics scale 1.2,0.6 front\n"
     << "set key noautotitle samplen 2.2 spacing 1.15\n"
     << "set style fill solid 1.0\n";
}

void write_grid(std::ostream& gp) { gp << "set grid back lt 1 lw 0.6 lc rgb '#dcdcdc'\n"; }

Box grid_cell(int row, int col, int rows, int cols, const Box& frame, double hgap, double vgap) {
  const double width = (frame.right - frame.left - hgap * (cols - 1)) / cols;
  const double height = (frame.top - frame.bottom - vgap * (rows - 1)) / rows;
  const double left = frame.left + col * (width + hgap);
  const double top = frame.top - row * (height + vgap);
  return {left, left + width, top - height, top};
}

void write_panel_row(std::ostream& gp, const PanelRow& row, int panels, const std::function<void(int)>& draw) {
  const CanvasSize size = row.canvas(panels);
  const double axis = static_cast<double>(row.axis_width) / size.width;
  const Box frame{axis, 1.0 - static_cast<double>(row.right_pad) / size.width,
                  static_cast<double>(row.bottom_pad) / size.height,
                  1.0 - static_cast<double>(row.top_pad) / size.height};
  for (int i = 0; i < panels; ++i) {
    write_margins(gp, grid_cell(0, i, 1, panels, frame, axis, 0.0));
    draw(i);
  }
}

void write_margins(std::ostream& gp, const Box& box) {
  gp << "set lmargin at screen " << box.left << "\nset rmargin at screen " << box.right << "\nset bmargin at screen "
     << box.bottom << "\nset tmargin at screen " << box.top << "\n";
}

void write_key_strip(std::ostream& gp, const Box& box, const std::string& entries) {
  write_margins(gp, box);
  gp << "unset border\nunset tics\nunset grid\nunset title\nunset xlabel\nunset ylabel\nunset y2label\n"
     << "unset label\nunset arrow\nunset object\nunset colorbox\nset size noratio\n"
     << "set xrange [0:1]\nset yrange [0:1]\n"
     << "set key default\nset key inside center center horizontal Left reverse samplen 4 width 1 maxrows 1\n"
     << "plot NaN notitle, " << entries << "\n";
}

void write_drum(std::ostream& gp, double radius_m, int first_id) {
  const double r = radius_m * kMillimetre;
  gp << "set object " << first_id << " circle at 0," << r << " size " << r << " behind fc rgb '" << kDrumFill
     << "' fs solid 1.0 noborder\n"
     << "set object " << first_id + 1 << " circle at 0," << r << " size " << r << " front fs empty border lc rgb '"
     << kDrumLine << "' lw 2\n";
}

void write_drum_ranges(std::ostream& gp, double radius_m) {
  const double r = radius_m * kMillimetre;
  gp << "set size ratio -1\n"
     << "set xrange [" << -1.04 * r << ":" << 1.04 * r << "]\n"
     << "set yrange [" << -0.04 * r << ":" << 2.04 * r << "]\n";
}

}  // namespace drumseg::plots::style
