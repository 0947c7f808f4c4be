// The system's reason for an errno value (see output_error.hpp).
#include "alidade/io/files/output_error.hpp"

#include <system_error>

namespace alidade::io {

std::string system_reason(int error_number) {
  return std::generic_category().message(error_number);
}

}  // namespace alidade::io
