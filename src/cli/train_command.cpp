// reactgan train: train the reactive GAN on SBU or the synthetic default.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "model/train/compute_threads.h"
#include "model/train/trainer.h"
#include "src/cli/commands.h"
#include "src/cli/data_options.h"
#include "src/cli/model_options.h"
#include "src/cli/training_commands.h"
#include "src/cli/training_progress.h"
#include "src/cli/worker_launcher.h"

namespace reactgan::cli {

namespace {

struct TrainOptions {
  DataSource source;
  std::optional<Roles> roles;  // --roles; unset: training_roles()
  SplitOptions split;
  ModelOptions model;
  std::string out;
  int epochs = kDefaultEpochs;
  int checkpoint_every = 10;
  bool resume = false, force = false;
  int nproc = 1;
  DataParallelOptions parallel;
};

// Trains into options.out (with --nproc, rank 0 of local workers) and says what it did.
void run_train(const TrainOptions& o, const CLI::App& command) {
  const ExperimentData data = load_experiment(o.source, o.split);
  std::printf("data: %s\n", data.description.c_str());
  TrainRequest request;
  request.config = make_model_config(o.model, o.source);
  request.config.class_ids = data.class_ids;
  request.model_dir = o.out;
  request.epochs = o.epochs;
  request.checkpoint_every = o.checkpoint_every;
  request.resume = o.resume;
  request.force = o.force;
  request.stop = interrupt_flag();
  request.parallel = o.parallel;
  std::unique_ptr<LocalWorkers> workers;
  if (o.nproc > 1) {
    request.parallel.rank = 0;
    request.parallel.world_size = o.nproc;
    workers = std::make_unique<LocalWorkers>(o.nproc, request.parallel.master);
    // The workers share the cores out (OMP_NUM_THREADS); rank 0 takes its share too.
    if (command.count("--threads") == 0) set_compute_threads(0);
    std::printf(
        "data-parallel: %d processes (c10d Gloo at %s), %d sequences each per batch "
        "of %d\n",
        o.nproc, request.parallel.master.c_str(),
        (request.config.batch_size + o.nproc - 1) / o.nproc, request.config.batch_size);
  }
  catch_interrupts(true);
  std::printf("model: %s generator, %d units per part, %d decoder units; %s\n",
              request.config.generator.c_str(), request.config.part_units,
              request.config.decoder_units, o.out.c_str());
  std::printf("compute: %d thread%s, BLAS %s\n", compute_threads(),
              compute_threads() == 1 ? "" : "s", blas_library().c_str());
  TrainingProgress progress("training");
  request.on_epoch = [&](const EpochReport& report) { progress(report); };
  const TrainResult result = train_reaction_gan(request, data.train, data.validation);
  if (workers) workers->wait();
  catch_interrupts(false);
  progress.finish();
  if (!request.parallel.writes_files()) return;  // rank 0 reports for the job
  if (result.interrupted)
    std::printf("interrupted at epoch %d: checkpoint written; continue with --resume\n",
                result.epochs_done);
  std::printf("best %s %.4f at epoch %d; model in %s\n",
              result.has_validation ? "validation AFD" : "training L1 (no validation sequences)",
              result.best_validation_afd, result.best_epoch, o.out.c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* command =
      app.add_subcommand("train", std::string(training_command_description("train")));
  add_data_source_options(*command, options->source);
  add_roles_option(*command, options->roles, "actor-first; --paper: recorded");
  add_split_options(*command, options->split);
  add_model_options(*command, options->model);
  command
      ->add_option("--out", options->out,
                   "model folder to write (config.json, checkpoint.pt, generator.safetensors)")
      ->required();
  command
      ->add_option("--epochs", options->epochs,
                   "total epochs (a resumed run counts the earlier ones)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--checkpoint-every", options->checkpoint_every,
                   "write checkpoint.pt every N epochs")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_flag("--force", options->force,
                    "train into --out even when it holds files that are not part of a model "
                    "(their config.json, if any, is replaced)");
  command->add_flag("--resume", options->resume,
                    "continue the run in --out exactly where it stopped");
  auto* nproc =
      command
          ->add_option("--nproc", options->nproc,
                       "data-parallel over N processes on this machine (c10d Gloo): each takes "
                       "its share of every batch and the gradients are averaged")
          ->check(CLI::Range(1, 256))
          ->capture_default_str();
  command
      ->add_option("--rank", options->parallel.rank,
                   "multi-machine job: this worker's rank (0 serves --master and writes the "
                   "model)")
      ->check(CLI::NonNegativeNumber)
      ->excludes(nproc);
  command
      ->add_option("--world-size", options->parallel.world_size,
                   "multi-machine job: the number of workers in it")
      ->check(CLI::Range(1, 4096))
      ->excludes(nproc);
  command
      ->add_option("--master", options->parallel.master,
                   "multi-machine job: HOST:PORT of rank 0 (reachable from every worker)")
      ->capture_default_str()
      ->excludes(nproc);
  command->callback([options, command] {
    options->source.roles = options->resume ? resumed_roles(options->roles, options->out)
                                            : training_roles(options->roles, options->model);
    run_train(*options, *command);
  });
}

}  // namespace reactgan::cli
