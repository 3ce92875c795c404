#pragma once
// `--help` in words rather than CLI11's parser notation: "--wait SECONDS"
// style placeholders ("--wait NUMBER", "--goal NUMBER NUMBER", "--ids
// LIST"), the allowed range and the default after the description
// ("range 0.1 .. 3600; default 10"), flags without their "{false}", no
// "FLOAT:", "TEXT=[]" or "x 2". Installed on the app before the
// subcommands are added (CLI11 copies it into each).
#include <CLI/CLI.hpp>

#include <string>

namespace cp::app {

class PlainHelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_name(const CLI::Option* opt, bool is_positional) const override;
  std::string make_option_opts(const CLI::Option* opt) const override;
  std::string make_option_desc(const CLI::Option* opt) const override;
};

}  // namespace cp::app
