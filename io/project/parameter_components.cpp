// Parameter names read by the project format (see parameter_components.hpp).
#include "alidade/io/project/parameter_components.hpp"

#include "alidade/models/parameters/parameter_catalogue.hpp"

namespace alidade::io {

Kind input_kind(models::Quantity quantity) {
  using Q = models::Quantity;
  switch (quantity) {
    case Q::length:
      return Kind::length;
    case Q::velocity:
      return Kind::velocity;
    case Q::angle:
      return Kind::angle;
    case Q::angular_rate:
      return Kind::angular_rate;
    case Q::time:
      return Kind::time;
    case Q::scale:
      return Kind::ratio;
    case Q::image_length:
    case Q::image_correction:
      return Kind::image;
    case Q::per_image_1:
      return Kind::per_image_1;
    case Q::per_image_2:
      return Kind::per_image_2;
    case Q::per_image_4:
      return Kind::per_image_4;
    case Q::per_image_6:
      return Kind::per_image_6;
  }
  return Kind::ratio;
}

std::vector<ParameterComponent> parameter_components(std::string_view name) {
  std::vector<ParameterComponent> components;
  for (const models::NamedComponent& named : models::named_components(name)) {
    const auto& info = named.family->components[static_cast<std::size_t>(named.component)];
    components.push_back({named.completion, input_kind(info.quantity)});
  }
  return components;
}

}  // namespace alidade::io
