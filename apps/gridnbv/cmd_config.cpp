// gridnbv config: print the whole parameter tree, or check a config file.
#include <iostream>

#include "common.hpp"

namespace gridnbv::cli {

void register_config(CLI::App& app) {
  auto* cmd = app.add_subcommand("config",
                                 "print every parameter with its default, or check a config file");
  auto dump = std::make_shared<bool>(false);
  auto file = std::make_shared<std::string>();
  cmd->add_flag("--dump", *dump,
                "print the whole tree as YAML (with --config: as that file sets it)");
  cmd->add_option("--config,--check", *file, "a config file to load and check");
  cmd->callback([=] {
    const Config c = file->empty() ? Config{} : load_config(*file);
    if (*dump || file->empty())
      std::cout << dump_config(c);
    else
      std::cout << *file << ": ok\n";
  });
}

}  // namespace gridnbv::cli
