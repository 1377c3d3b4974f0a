#pragma once
// The files that run a sweep as a Slurm job array (docs/sweep.md): one array task per shard,
// each `hic-sim sweep FILE --shard $SLURM_ARRAY_TASK_ID/N --resume`, and a merge job that
// starts when every task has succeeded (afterok), submitted together by submit.sh.
//
// Every value that reaches a script is checked first (docs/reliability.md, "Slurm scripts"):
// no value may hold a control character (a newline would end a comment or an #SBATCH line and
// start a command), and a value on an #SBATCH line may hold no white space or quote (sbatch
// splits and unquotes those lines itself, so the option would not be the one written). Paths
// on command lines are single-quoted.
#include <string>
#include <vector>

namespace hic::sweep {

struct SlurmOptions {
  std::string program;     // absolute path of hic-sim
  std::string sweep_file;  // absolute
  std::string out_dir;     // absolute
  std::string job_name;    // the sweep's name; characters sbatch would split on become '_'
  int shards = 1;
  int cpus_per_task = 1;
  std::string partition, time;
  std::vector<std::string> extra;  // further #SBATCH options, as given ("--mem=2G")
};

struct SlurmScripts {
  std::string array, merge, submit;  // the texts of sweep.sbatch, merge.sbatch, submit.sh
};

struct SlurmFiles {
  std::string array_script, merge_script, submit_script;
};

// The scripts' texts; InputError naming the option when a value cannot be written safely.
SlurmScripts slurm_scripts(const SlurmOptions& options);

// Writes DIR/sweep.sbatch, DIR/merge.sbatch and DIR/submit.sh (InputError as above, IoError
// on failure), nothing when a value is refused.
SlurmFiles write_slurm_files(const SlurmOptions& options);

// Single quotes for the shell: 'it'\''s'.
std::string shell_quoted(const std::string& text);

// The job name sbatch gets for a sweep name: every byte outside [A-Za-z0-9._+-] becomes '_'.
std::string slurm_job_name(const std::string& name);

}  // namespace hic::sweep
