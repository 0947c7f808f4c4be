// A straight line y = a + b x fitted by alidade::lsq, checked against the
// closed-form least-squares solution
//     b = Sxy / Sxx,  a = ybar - b xbar,  s0^2 = sum v^2 / (n - 2),
//     sigma_b = s0 / sqrt(Sxx),
// with Sxx = sum (x - xbar)^2 and Sxy = sum (x - xbar)(y - ybar), for
// observations of equal weight (sigma 1). Prints the estimates and exits 0
// when both agree, 1 otherwise.
#include <alidade/lsq/adjustment.hpp>
#include <alidade/lsq/covariance.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace alidade;

namespace {

// One observation y at abscissa x of the line (a, b): residual a + b x - y.
class LineModel final : public lsq::SizedObservationModel<1, 2, 2> {
 public:
  std::string kind() const override { return "line"; }
  bool evaluate(const double* data, const double* const* blocks, double* residual,
                double* const* jacobians) const override {
    const double y = data[0], x = data[1];
    residual[0] = blocks[0][0] + blocks[0][1] * x - y;
    if (jacobians && jacobians[0]) {
      jacobians[0][0] = 1;
      jacobians[0][1] = x;
    }
    return true;
  }
};

struct Line {
  double a, b, s0, sigma_b;
};

Line closed_form(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double xbar = 0, ybar = 0;
  for (std::size_t i = 0; i < x.size(); ++i) xbar += x[i] / n, ybar += y[i] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxx += (x[i] - xbar) * (x[i] - xbar), sxy += (x[i] - xbar) * (y[i] - ybar);
  const double b = sxy / sxx, a = ybar - b * xbar;
  double vv = 0;
  for (std::size_t i = 0; i < x.size(); ++i) vv += std::pow(a + b * x[i] - y[i], 2);
  const double s0 = std::sqrt(vv / (n - 2));
  return {a, b, s0, s0 / std::sqrt(sxx)};
}

Line adjusted(const std::vector<double>& x, const std::vector<double>& y) {
  lsq::Problem problem;
  const auto names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"a", "b"});
  const double start[2] = {0, 0};
  const lsq::BlockId line = problem.add_block("line", names, start);
  const lsq::ModelId model = problem.add_model(std::make_shared<LineModel>());
  const lsq::GroupId group = problem.add_group("y");
  for (std::size_t i = 0; i < x.size(); ++i) {
    const lsq::BlockId blocks[1] = {line};
    const double data[2] = {y[i], x[i]};
    const double sigma[1] = {1.0};
    problem.add_observation_sigmas(model, blocks, data, sigma, group);
  }
  lsq::Adjustment adjustment(problem, lsq::SolverOptions{});
  const lsq::SolverSummary summary = adjustment.solve();
  if (!summary.converged()) std::printf("not converged: %s\n", summary.message.c_str());
  const double qbb = adjustment.covariance().cofactor(line, line)(1, 1);
  return {problem.values(line)[0], problem.values(line)[1], summary.sigma0,
          summary.sigma0 * std::sqrt(qbb)};
}

bool agree(double value, double reference) {
  // The line is linear in (a, b): one Gauss-Newton step solves it exactly,
  // so the two differ by rounding only (values of order 1, ten observations).
  return std::abs(value - reference) <= 1e-9 * std::max(1.0, std::abs(reference));
}

}  // namespace

int main() {
  // y = 2 + 0.5 x with fixed deviations of a few hundredths.
  const std::vector<double> x{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<double> deviation{0.03, -0.02, 0.01, 0.04, -0.05,
                                      0.02, -0.01, 0.00, 0.03, -0.04};
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(2 + 0.5 * x[i] + deviation[i]);
  const Line fit = adjusted(x, y), reference = closed_form(x, y);
  std::printf("alidade::lsq: a %.12f b %.12f s0 %.12f sigma_b %.12f\n", fit.a, fit.b, fit.s0,
              fit.sigma_b);
  std::printf("closed form:  a %.12f b %.12f s0 %.12f sigma_b %.12f\n", reference.a, reference.b,
              reference.s0, reference.sigma_b);
  const bool same = agree(fit.a, reference.a) && agree(fit.b, reference.b) &&
                    agree(fit.s0, reference.s0) && agree(fit.sigma_b, reference.sigma_b);
  std::printf("%s\n", same ? "line fit agrees with the closed form" : "line fit DIFFERS");
  return same ? 0 : 1;
}
