# alidade::io: reading and writing only: the project format (project/), other formats (formats/), reports (report/) and file helpers (files/).
file(GLOB_RECURSE io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_io ${io_sources})
add_library(alidade::io ALIAS alidade_io)
alidade_include_directory(alidade_io io PUBLIC)
target_link_libraries(alidade_io PUBLIC alidade::models alidade::base fmt::fmt nlohmann_json::nlohmann_json)
# BAL problem files may be bzip2-compressed.
find_package(BZip2 REQUIRED)
target_link_libraries(alidade_io PRIVATE BZip2::BZip2)
