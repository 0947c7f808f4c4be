// The huge-page helpers of lsq/huge_pages.hpp, for the parser's buffers.
#pragma once

#include "lsq/huge_pages.hpp"

namespace alidade::io {

using lsq::advise_huge_pages;
using lsq::push_back_advised;
using lsq::reserve_advised;

}  // namespace alidade::io
