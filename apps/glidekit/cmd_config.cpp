// glidekit config: the run as glidekit sees it, after builtin:/file: resolution and --set.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/io/sim_config.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_config {
namespace {

struct Options {
  RunOptions run;
  bool data_dir = false;
  bool keys = false;
};

// Every key the run's readers asked for, with what they expect and their default: the schema
// as the code defines it (docs/config-keys.md is this table for the default run).
void print_keys(const io::RunTree& tree, bool json) {
  io::read_sim_run(tree);
  const auto& fields = tree.log()->fields();
  if (json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& f : fields)
      arr.push_back({{"key", f.path}, {"expected", f.expected}, {"default", f.default_value}});
    print_json({{"keys", arr}});
    return;
  }
  std::cout << "| key | expected | default |\n|---|---|---|\n";
  for (const auto& f : fields)
    std::cout << "| `" << f.path << "` | " << f.expected << " | "
              << (f.default_value.empty() ? "required" : f.default_value) << " |\n";
}

const bool registered = register_command(
    {"config", "Print a run's configuration after builtin:/file: resolution and --set overrides",
     90, [](CLI::App& sub) -> Action {
       auto opts = std::make_shared<Options>();
       add_run_options(sub, opts->run);
       sub.add_flag("--data-dir", opts->data_dir,
                    "Print the directory of built-in data and where it was found");
       sub.add_flag("--keys", opts->keys,
                    "List every key the run's readers use, with expected values and defaults");
       return [opts]() -> int {
         if (opts->data_dir) {
           if (opts->run.json)
             print_json({{"data_dir", io::data_dir().string()}, {"origin", io::data_dir_origin()}});
           else
             std::cout << io::data_dir().string() << " (" << io::data_dir_origin() << ")\n";
           return 0;
         }
         const io::RunTree tree = load_run(opts->run);
         if (opts->keys) {
           print_keys(tree, opts->run.json);
           return 0;
         }
         if (opts->run.json) {
           print_json({{"yaml", tree.to_yaml()}});
         } else {
           std::cout << tree.to_yaml();
         }
         return 0;
       };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_config
