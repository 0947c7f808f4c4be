// libFuzzer target for io::parse_project_text (see docs/fuzzing.md).
//
// The input is one or more files separated by lines holding only `%%%`: the
// first is main.adj, the others 1.adj, 2.adj, ... and main.adj may include
// them (or itself, or files that do not exist). A finding is anything but a
// clean parse or a models::InputError: a crash, a sanitizer report, another
// exception, or an InputError whose message does not start with a file name
// the parser was given.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/models/input_error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSeparator = "\n%%%\n";
  std::map<std::string, std::string> files;
  std::string_view main_text = input;
  std::size_t cut = input.find(kSeparator);
  if (cut != std::string_view::npos) {
    main_text = input.substr(0, cut);
    std::string_view rest = input.substr(cut + kSeparator.size());
    for (int n = 1; n <= 8; ++n) {
      cut = rest.find(kSeparator);
      files[std::to_string(n) + ".adj"] = std::string(rest.substr(0, cut));
      if (cut == std::string_view::npos) break;
      rest.remove_prefix(cut + kSeparator.size());
    }
  }
  const alidade::io::IncludeReader read =
      [&files](const std::filesystem::path& path) -> std::optional<std::string> {
    const auto found = files.find(path.string());
    if (found == files.end()) return std::nullopt;
    return found->second;
  };
  try {
    const alidade::models::Block block =
        alidade::io::parse_project_text(main_text, "main.adj", read);
    (void)block;
  } catch (const alidade::models::InputError& error) {
    const std::string_view message = error.what();
    if (!(message.starts_with("main.adj:") ||
          (message.size() > 1 && message[0] >= '1' && message[0] <= '9'))) {
      std::abort();  // an error that does not name its file
    }
  }
  return 0;
}
