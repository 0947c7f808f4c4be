// A minimal SVG writer for the plots of io/report/svg_plots.hpp: elements as text,
// panels that map data coordinates to pixels (y up), axes with "nice" ticks
// and labels, and the atomic write of a finished document.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace alidade::io::svg {

// Escapes & < > " for text and attribute values.
std::string escape(const std::string& text);

// A tick label with as many decimals as the tick step needs (no exponent).
std::string tick_label(double value, double step);

// Tick positions covering [lo, hi] at a 1, 2 or 5 times 10^k step, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

// A panel: a pixel rectangle showing the data range [x0, x1] x [y0, y1].
struct Panel {
  double left = 0, top = 0, width = 0, height = 0;  // px
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;            // data
  double px(double x) const;
  double py(double y) const;
  // Widens the range of the longer data span so one data unit is as long on both axes.
  void equal_scale();
};

class Document {
 public:
  Document(double width_px, double height_px, const std::string& title);

  void text(double x, double y, const std::string& s, const std::string& attributes = "");
  void line(double x1, double y1, double x2, double y2, const std::string& attributes);
  void polyline(const std::vector<std::pair<double, double>>& points_px,
                const std::string& attributes);
  void circle(double x, double y, double r, const std::string& attributes);
  void rect(double x, double y, double w, double h, const std::string& attributes);
  void path(const std::string& d, const std::string& attributes);
  // Frame, ticks with labels (x ticks only when `x_ticks`), axis labels and a
  // zero line when 0 is inside the y range.
  void axes(const Panel& panel, const std::string& x_label, const std::string& y_label,
            bool x_ticks = true);

  std::string str() const;

 private:
  double width_px_, height_px_;
  std::string body_;
};

// Writes `content` to `file` through a temporary name in the same folder and
// a rename (io/files/atomic_file.hpp); throws io::OutputError.
void write_atomic(const std::filesystem::path& file, const std::string& content);

}  // namespace alidade::io::svg
