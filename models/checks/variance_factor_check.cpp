// vce=on: the groups whose redundancy is too small for their variance
// factor to mean anything keep their a priori factor (see result_checks.hpp,
// lsq/procedures/variance_components.hpp): the relative sigma of an
// estimated factor is sqrt(2 / r).
#include "alidade/models/checks/result_checks.hpp"

#include <cmath>
#include <cstdio>

namespace alidade::models {

void warn_about_kept_variance_factors(AdjustmentResult& result) {
  const VarianceComponentResult& vce = result.variance_components;
  for (const std::string& group : vce.kept) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "variance factor of %s not estimated: redundancy below %.0f (relative sigma of "
                  "the factor above %.2f), a priori factor kept; give the group more observations "
                  "or leave vce off",
                  group.c_str(), vce.minimum_redundancy, std::sqrt(2 / vce.minimum_redundancy));
    result.warnings.push_back({"variance_factor_kept", text});
  }
}

}  // namespace alidade::models
