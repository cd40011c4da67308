// glidekit paper: the seed paper's study, reproduced (study/paper.hpp).
//
//   glidekit paper [--out DIR] [--cycles N] [--jobs N] [--set K=V] [--json]
// Writes DIR/paper.md, DIR/paper.json and the figures' data (docs/paper-reproduction.md lists
// the files); prints the table (or, with --json, paper.json) on stdout, progress on stderr.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/study/paper.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_paper {
namespace {

struct Options {
  std::string out;
  std::string run_file;
  std::vector<std::string> sets;
  std::int64_t cycles = 2;
  unsigned jobs = 0;
  bool json = false;
};

int run(const Options& o) {
  study::PaperOptions po;
  if (!o.out.empty()) po.out_dir = o.out;
  if (!o.run_file.empty()) po.run_file = o.run_file;
  po.sets = o.sets;
  po.cycles = o.cycles;
  po.jobs = o.jobs;
  po.progress = true;
  const study::PaperResult r = study::reproduce_paper(po);
  if (o.json) {
    print_json(study::to_json(r));
  } else {
    std::cout << study::to_markdown(r);
    if (!r.written.empty()) {
      std::cout << "\nwrote:\n";
      for (const auto& p : r.written) std::cout << "  " << p.string() << '\n';
    }
  }
  return 0;
}

const bool registered = register_command(
    {"paper", "Reproduce the seed paper's study, figure by figure", 66,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       sub.add_option("--out", o->out, "Write paper.md, paper.json and the figures' data into DIR");
       sub.add_option("--run", o->run_file,
                      "Run file to use instead of the built-in paper-east-sea run")
           ->check(CLI::ExistingFile);
       sub.add_option("--set", o->sets, "Override a value of the run: --set section.key=VALUE")
           ->type_name("KEY=VALUE");
       sub.add_option("--cycles", o->cycles,
                      "Yo-yo cycles per simulated flight (the first is not averaged)")
           ->check(CLI::Range(std::int64_t{2}, std::int64_t{100}));
       sub.add_option("--jobs", o->jobs, "Threads (default: all cores)");
       add_json_flag(sub, o->json);
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_paper
