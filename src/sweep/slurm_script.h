#pragma once
// The files that run a sweep as a Slurm job array (docs/sweep.md): one array task per shard,
// each `hic-sim sweep FILE --shard $SLURM_ARRAY_TASK_ID/N --resume`, and a merge job that
// starts when every task has succeeded (afterok), submitted together by submit.sh.
#include <string>
#include <vector>

namespace hic::sweep {

struct SlurmOptions {
  std::string program;     // absolute path of hic-sim
  std::string sweep_file;  // absolute
  std::string out_dir;     // absolute
  std::string job_name;
  int shards = 1;
  int cpus_per_task = 1;
  std::string partition, time;
  std::vector<std::string> extra;  // further #SBATCH options, as given ("--mem=2G")
};

struct SlurmFiles {
  std::string array_script, merge_script, submit_script;
};

// Writes DIR/sweep.sbatch, DIR/merge.sbatch and DIR/submit.sh (IoError on failure).
SlurmFiles write_slurm_files(const SlurmOptions& options);

}  // namespace hic::sweep
