// NIST StRD model functions and their analytic gradients. Each formula
// returns f(x; b) and, when g is not null, writes df/db_j to g[j]; the
// derivative of every line is written next to it.
#include "alidade/nist/nist_functions.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace alidade::nist {
namespace {

using std::numbers::pi;

// y = b1*(1 - exp(-b2*x))                        (Misra1a, BoxBOD)
double exponential_rise(const double* x, const double* b, double* g) {
  const double e = std::exp(-b[1] * x[0]);
  if (g) {
    g[0] = 1 - e;
    g[1] = b[0] * x[0] * e;
  }
  return b[0] * (1 - e);
}

// y = b1*(1 - (1 + b2*x/2)^-2)                  (Misra1b)
double misra1b(const double* x, const double* b, double* g) {
  const double u = 1 + b[1] * x[0] / 2;
  const double u2 = 1 / (u * u);
  if (g) {
    g[0] = 1 - u2;
    g[1] = b[0] * x[0] * u2 / u;  // b1 * 2 u^-3 * x/2
  }
  return b[0] * (1 - u2);
}

// y = b1*(1 - (1 + 2*b2*x)^-1/2)                (Misra1c)
double misra1c(const double* x, const double* b, double* g) {
  const double u = 1 + 2 * b[1] * x[0];
  const double s = 1 / std::sqrt(u);
  if (g) {
    g[0] = 1 - s;
    g[1] = b[0] * x[0] * s / u;  // b1 * (1/2) u^-3/2 * 2x
  }
  return b[0] * (1 - s);
}

// y = b1*b2*x / (1 + b2*x)                       (Misra1d)
double misra1d(const double* x, const double* b, double* g) {
  const double u = 1 + b[1] * x[0];
  if (g) {
    g[0] = b[1] * x[0] / u;
    g[1] = b[0] * x[0] / (u * u);
  }
  return b[0] * b[1] * x[0] / u;
}

// y = exp(-b1*x) / (b2 + b3*x)                   (Chwirut1, Chwirut2)
double chwirut(const double* x, const double* b, double* g) {
  const double d = b[1] + b[2] * x[0];
  const double f = std::exp(-b[0] * x[0]) / d;
  if (g) {
    g[0] = -x[0] * f;
    g[1] = -f / d;
    g[2] = -x[0] * f / d;
  }
  return f;
}

// y = b1*exp(-b2*x) + b3*exp(-b4*x) + b5*exp(-b6*x)   (Lanczos1, 2, 3)
double lanczos(const double* x, const double* b, double* g) {
  double f = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::exp(-b[2 * k + 1] * x[0]);
    f += b[2 * k] * e;
    if (g) {
      g[2 * k] = e;
      g[2 * k + 1] = -x[0] * b[2 * k] * e;
    }
  }
  return f;
}

// y = b1*exp(-b2*x) + b3*exp(-(x-b4)^2/b5^2) + b6*exp(-(x-b7)^2/b8^2)   (Gauss1, 2, 3)
double gauss(const double* x, const double* b, double* g) {
  const double e = std::exp(-b[1] * x[0]);
  double f = b[0] * e;
  if (g) {
    g[0] = e;
    g[1] = -x[0] * b[0] * e;
  }
  for (int k : {2, 5}) {
    const double d = x[0] - b[k + 1];
    const double w = b[k + 2];
    const double h = std::exp(-d * d / (w * w));
    f += b[k] * h;
    if (g) {
      g[k] = h;
      g[k + 1] = b[k] * h * 2 * d / (w * w);          // d/db4 of -(x-b4)^2/b5^2 = 2(x-b4)/b5^2
      g[k + 2] = b[k] * h * 2 * d * d / (w * w * w);  // d/db5 of -(x-b4)^2/b5^2 = 2(x-b4)^2/b5^3
    }
  }
  return f;
}

// y = b1*x^b2                                    (DanWood; x > 0)
double danwood(const double* x, const double* b, double* g) {
  const double p = std::pow(x[0], b[1]);
  if (g) {
    g[0] = p;
    g[1] = b[0] * p * std::log(x[0]);
  }
  return b[0] * p;
}

// y = (b1 + b2*x + ... + bn*x^(n-1)) / (1 + b(n+1)*x + ... + b(n+m)*x^m),
// the rational class with a numerator of n and a denominator of m coefficients.
template <int N, int M>
double rational(const double* x, const double* b, double* g) {
  double num = 0;
  double den = 1;
  double power = 1;  // x^i
  std::array<double, (N > M ? N : M) + 1> powers{};
  for (int i = 0; i <= (N > M ? N : M); ++i) {
    powers[i] = power;
    power *= x[0];
  }
  for (int i = 0; i < N; ++i) num += b[i] * powers[i];
  for (int i = 1; i <= M; ++i) den += b[N + i - 1] * powers[i];
  const double f = num / den;
  if (g) {
    for (int i = 0; i < N; ++i) g[i] = powers[i] / den;
    for (int i = 1; i <= M; ++i) g[N + i - 1] = -f * powers[i] / den;
  }
  return f;
}

// log(y) = b1 - b2*x1*exp(-b3*x2)                (Nelson)
double nelson(const double* x, const double* b, double* g) {
  const double e = std::exp(-b[2] * x[1]);
  if (g) {
    g[0] = 1;
    g[1] = -x[0] * e;
    g[2] = b[1] * x[0] * x[1] * e;
  }
  return b[0] - b[1] * x[0] * e;
}

// y = b1*(x^2 + x*b2) / (x^2 + x*b3 + b4)       (MGH09)
double mgh09(const double* x, const double* b, double* g) {
  const double num = x[0] * x[0] + x[0] * b[1];
  const double den = x[0] * x[0] + x[0] * b[2] + b[3];
  const double f = b[0] * num / den;
  if (g) {
    g[0] = num / den;
    g[1] = b[0] * x[0] / den;
    g[2] = -f * x[0] / den;
    g[3] = -f / den;
  }
  return f;
}

// y = b1*exp(b2/(x + b3))                        (MGH10)
double mgh10(const double* x, const double* b, double* g) {
  const double d = x[0] + b[2];
  const double e = std::exp(b[1] / d);
  if (g) {
    g[0] = e;
    g[1] = b[0] * e / d;
    g[2] = -b[0] * e * b[1] / (d * d);
  }
  return b[0] * e;
}

// y = b1 + b2*exp(-x*b4) + b3*exp(-x*b5)         (MGH17)
double mgh17(const double* x, const double* b, double* g) {
  const double e4 = std::exp(-x[0] * b[3]);
  const double e5 = std::exp(-x[0] * b[4]);
  if (g) {
    g[0] = 1;
    g[1] = e4;
    g[2] = e5;
    g[3] = -x[0] * b[1] * e4;
    g[4] = -x[0] * b[2] * e5;
  }
  return b[0] + b[1] * e4 + b[2] * e5;
}

// y = b1 - b2*x - atan2(b3, x - b4)/pi           (Roszman1)
// d atan2(s, c) = (c ds - s dc) / (s^2 + c^2), with s = b3, c = x - b4.
double roszman1(const double* x, const double* b, double* g) {
  const double c = x[0] - b[3];
  if (g) {
    const double r2 = b[2] * b[2] + c * c;
    g[0] = 1;
    g[1] = -x[0];
    g[2] = -c / (pi * r2);
    g[3] = -b[2] / (pi * r2);  // dc/db4 = -1
  }
  return b[0] - b[1] * x[0] - std::atan2(b[2], c) / pi;
}

// y = b1 + b2*cos(2 pi x/12) + b3*sin(2 pi x/12) + b5*cos(2 pi x/b4) + b6*sin(2 pi x/b4)
//        + b8*cos(2 pi x/b7) + b9*sin(2 pi x/b7)                     (ENSO)
// With t = 2 pi x / P, dt/dP = -t/P.
double enso(const double* x, const double* b, double* g) {
  const double t12 = 2 * pi * x[0] / 12;
  double f = b[0] + b[1] * std::cos(t12) + b[2] * std::sin(t12);
  if (g) {
    g[0] = 1;
    g[1] = std::cos(t12);
    g[2] = std::sin(t12);
  }
  for (int k : {3, 6}) {
    const double t = 2 * pi * x[0] / b[k];
    const double c = std::cos(t);
    const double s = std::sin(t);
    f += b[k + 1] * c + b[k + 2] * s;
    if (g) {
      g[k] = (b[k + 1] * s - b[k + 2] * c) * t / b[k];
      g[k + 1] = c;
      g[k + 2] = s;
    }
  }
  return f;
}

// y = b1 / (1 + exp(b2 - b3*x))                  (Rat42)
double rat42(const double* x, const double* b, double* g) {
  const double e = std::exp(b[1] - b[2] * x[0]);
  const double u = 1 + e;
  if (g) {
    g[0] = 1 / u;
    g[1] = -b[0] * e / (u * u);
    g[2] = b[0] * e * x[0] / (u * u);
  }
  return b[0] / u;
}

// y = b1 / (1 + exp(b2 - b3*x))^(1/b4)           (Rat43)
double rat43(const double* x, const double* b, double* g) {
  const double e = std::exp(b[1] - b[2] * x[0]);
  const double u = 1 + e;
  const double f = b[0] * std::pow(u, -1 / b[3]);
  if (g) {
    g[0] = f / b[0];
    g[1] = -f * e / (b[3] * u);              // d u^(-1/b4)/db2 = -(1/b4) u^(-1/b4-1) e
    g[2] = f * e * x[0] / (b[3] * u);        // du/db3 = -x e
    g[3] = f * std::log(u) / (b[3] * b[3]);  // d(-log(u)/b4)/db4 = log(u)/b4^2
  }
  return f;
}

// y = (b1/b2) * exp(-0.5*((x - b3)/b2)^2)        (Eckerle4)
// With t = (x - b3)/b2: dt/db2 = -t/b2, dt/db3 = -1/b2.
double eckerle4(const double* x, const double* b, double* g) {
  const double t = (x[0] - b[2]) / b[1];
  const double f = b[0] / b[1] * std::exp(-0.5 * t * t);
  if (g) {
    g[0] = f / b[0];
    g[1] = f * (t * t - 1) / b[1];
    g[2] = f * t / b[1];
  }
  return f;
}

// y = b1*(b2 + x)^(-1/b3)                        (Bennett5)
double bennett5(const double* x, const double* b, double* g) {
  const double u = b[1] + x[0];
  const double f = b[0] * std::pow(u, -1 / b[2]);
  if (g) {
    g[0] = f / b[0];
    g[1] = -f / (b[2] * u);
    g[2] = f * std::log(u) / (b[2] * b[2]);
  }
  return f;
}

struct Entry {
  std::string_view name;
  int parameters;
  int predictors;
  bool log_response;
  NistFunction::Formula formula;
};

constexpr std::array<Entry, 27> kEntries{{
    // lower difficulty
    {"Misra1a", 2, 1, false, exponential_rise},
    {"Chwirut2", 3, 1, false, chwirut},
    {"Chwirut1", 3, 1, false, chwirut},
    {"Lanczos3", 6, 1, false, lanczos},
    {"Gauss1", 8, 1, false, gauss},
    {"Gauss2", 8, 1, false, gauss},
    {"DanWood", 2, 1, false, danwood},
    {"Misra1b", 2, 1, false, misra1b},
    // average difficulty
    {"Kirby2", 5, 1, false, rational<3, 2>},
    {"Hahn1", 7, 1, false, rational<4, 3>},
    {"Nelson", 3, 2, true, nelson},
    {"MGH17", 5, 1, false, mgh17},
    {"Lanczos1", 6, 1, false, lanczos},
    {"Lanczos2", 6, 1, false, lanczos},
    {"Gauss3", 8, 1, false, gauss},
    {"Misra1c", 2, 1, false, misra1c},
    {"Misra1d", 2, 1, false, misra1d},
    {"Roszman1", 4, 1, false, roszman1},
    {"ENSO", 9, 1, false, enso},
    // higher difficulty
    {"MGH09", 4, 1, false, mgh09},
    {"Thurber", 7, 1, false, rational<4, 3>},
    {"BoxBOD", 2, 1, false, exponential_rise},
    {"Rat42", 3, 1, false, rat42},
    {"MGH10", 3, 1, false, mgh10},
    {"Eckerle4", 3, 1, false, eckerle4},
    {"Rat43", 4, 1, false, rat43},
    {"Bennett5", 3, 1, false, bennett5},
}};

constexpr std::array<std::string_view, kEntries.size()> kNames = [] {
  std::array<std::string_view, kEntries.size()> names{};
  for (std::size_t i = 0; i < kEntries.size(); ++i) names[i] = kEntries[i].name;
  return names;
}();

}  // namespace

double NistFunction::evaluate(std::span<const double> x, std::span<const double> b,
                              double* gradient) const {
  assert(static_cast<int>(x.size()) == predictor_count_);
  assert(static_cast<int>(b.size()) == parameter_count_);
  return formula_(x.data(), b.data(), gradient);
}

double NistFunction::response(double y) const {
  return log_response_ ? std::log(y) : y;
}

std::span<const std::string_view> nist_function_names() {
  return kNames;
}

std::shared_ptr<const NistFunction> nist_function(std::string_view name) {
  for (const Entry& e : kEntries) {
    if (e.name == name) {
      return std::make_shared<const NistFunction>(e.name, e.parameters, e.predictors,
                                                  e.log_response, e.formula);
    }
  }
  return nullptr;
}

}  // namespace alidade::nist
