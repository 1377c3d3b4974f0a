// Harness: the Slurm script writer (sweep/slurm_script.h). The input's bytes are the values a
// user or a shared sweep file controls (hic-sim's path, the sweep file's path, -o, the sweep
// name, --partition, --time, --sbatch-option...), separated by 0x01, and the shard and CPU
// counts. Either slurm_scripts refuses them (InputError) or every script it writes must read,
// line by line and word by word as bash reads it (tests/fuzz/shell_words.h), as exactly the
// intended commands with exactly the given values: no value may end a comment, split an
// #SBATCH line, or add a word or a command.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/error.h"
#include "fuzz_entry.h"
#include "shell_words.h"
#include "sweep/slurm_script.h"

namespace {

using hic::fuzz::shell_words;

[[noreturn]] void finding(const std::string& what, const std::string& script) {
  std::cerr << "slurm script finding: " << what << "\n----\n" << script << "----\n";
  std::abort();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) finding("the script does not end with a newline", text);
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// `#SBATCH OPTION`: exactly two white-space separated words, no quote (sbatch's own reading).
void expect_sbatch(const std::string& line, const std::string& option, const std::string& script) {
  if (line != "#SBATCH " + option) finding("#SBATCH line '" + line + "' is not '" + option + "'", script);
  for (const char c : option) {
    if (c == ' ' || c == '\t' || c == '\'' || c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20)
      finding("#SBATCH value with a separator or quote: " + line, script);
  }
}

void expect_comment(const std::string& line, const std::string& script) {
  if (line.empty() || line[0] != '#') finding("line '" + line + "' is not a comment", script);
}

void expect_words(const std::string& line, const std::vector<std::string>& words,
                  const std::string& script) {
  const auto got = shell_words(line);
  if (!got || *got != words) finding("command line '" + line + "' is not the intended words", script);
}

// The #SBATCH options every script has after its own, in order.
std::vector<std::string> common_sbatch(const hic::sweep::SlurmOptions& o) {
  std::vector<std::string> out;
  if (!o.partition.empty()) out.push_back("--partition=" + o.partition);
  if (!o.time.empty()) out.push_back("--time=" + o.time);
  for (const auto& e : o.extra) out.push_back(e);
  return out;
}

void check_array(const hic::sweep::SlurmOptions& o, const std::string& script) {
  const auto lines = lines_of(script);
  std::vector<std::string> sbatch = {"--job-name=" + hic::sweep::slurm_job_name(o.job_name),
                                     "--array=0-" + std::to_string(o.shards - 1),
                                     "--cpus-per-task=" + std::to_string(o.cpus_per_task),
                                     "--output=" + (std::filesystem::path(o.out_dir) / "logs" / "shard-%a.out").string()};
  for (const auto& s : common_sbatch(o)) sbatch.push_back(s);
  const std::size_t expected = 3 + sbatch.size() + 3;
  if (lines.size() != expected) finding("sweep.sbatch has " + std::to_string(lines.size()) + " lines", script);
  if (lines[0] != "#!/bin/bash") finding("no #!/bin/bash", script);
  expect_comment(lines[1], script);
  expect_comment(lines[2], script);
  for (std::size_t k = 0; k < sbatch.size(); ++k) expect_sbatch(lines[3 + k], sbatch[k], script);
  const std::size_t at = 3 + sbatch.size();
  expect_words(lines[at], {"set", "-euo", "pipefail"}, script);
  expect_comment(lines[at + 1], script);
  const std::string n = std::to_string(o.shards);
  expect_words(lines[at + 2],
               {"exec", o.program, "sweep", o.sweep_file, "--shard",
                "${SLURM_ARRAY_TASK_ID}/" + n, "-j",
                "${SLURM_CPUS_PER_TASK:-" + std::to_string(o.cpus_per_task) + "}", "-o",
                o.out_dir, "--resume"},
               script);
}

void check_merge(const hic::sweep::SlurmOptions& o, const std::string& script) {
  const auto lines = lines_of(script);
  std::vector<std::string> sbatch = {"--job-name=" + hic::sweep::slurm_job_name(o.job_name) + "-merge",
                                     "--cpus-per-task=1", "--output=" + (std::filesystem::path(o.out_dir) / "logs" / "merge.out").string()};
  for (const auto& s : common_sbatch(o)) sbatch.push_back(s);
  if (lines.size() != 2 + sbatch.size() + 2) finding("merge.sbatch line count", script);
  expect_comment(lines[1], script);
  for (std::size_t k = 0; k < sbatch.size(); ++k) expect_sbatch(lines[2 + k], sbatch[k], script);
  const std::size_t at = 2 + sbatch.size();
  expect_words(lines[at], {"set", "-euo", "pipefail"}, script);
  expect_words(lines[at + 1], {"exec", o.program, "sweep", "merge", o.out_dir}, script);
}

void check_submit(const hic::sweep::SlurmOptions& o, const std::string& script) {
  const auto lines = lines_of(script);
  if (lines.size() != 8) finding("submit.sh line count", script);
  expect_comment(lines[1], script);
  expect_words(lines[2], {"set", "-euo", "pipefail"}, script);
  expect_words(lines[3], {"cd", o.out_dir}, script);
  expect_words(lines[4], {"array=$(sbatch --parsable sweep.sbatch)"}, script);
  expect_words(lines[7], {"echo", "submitted array job ${array} (" + std::to_string(o.shards) +
                                      " shards) and merge job ${merge%%;*}"},
               script);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  hic::sweep::SlurmOptions o;
  o.shards = 1 + data[0] % 64;
  o.cpus_per_task = 1 + data[1] % 16;
  std::vector<std::string> fields(1);
  for (std::size_t k = 2; k < size; ++k) {
    if (data[k] == 0x01) {
      fields.emplace_back();
    } else {
      fields.back() += static_cast<char>(data[k]);
    }
  }
  fields.resize(std::max<std::size_t>(fields.size(), 6));
  // Paths come absolute from the CLI; the fuzzer's own start with '/' when they do not.
  const auto absolute = [](const std::string& s) { return s.empty() || s[0] != '/' ? "/" + s : s; };
  o.program = absolute(fields[0]);
  o.sweep_file = absolute(fields[1]);
  o.out_dir = absolute(fields[2]);
  o.job_name = fields[3];
  o.partition = fields[4];
  o.time = fields[5];
  for (std::size_t k = 6; k < fields.size(); ++k) o.extra.push_back(fields[k]);
  hic::sweep::SlurmScripts scripts;
  try {
    scripts = hic::sweep::slurm_scripts(o);
  } catch (const hic::InputError&) {
    return 0;
  }
  check_array(o, scripts.array);
  check_merge(o, scripts.merge);
  check_submit(o, scripts.submit);
  return 0;
}
