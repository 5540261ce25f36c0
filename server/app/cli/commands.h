// The subcommands of `affmap`, one source file each (cmd_<name>.cpp).
#pragma once

#include <string>
#include <vector>

namespace affmap::cli {

/// Arguments after the subcommand name.
using Args = std::vector<std::string>;

/// `affmap synth --out DIR --seeds A-B [--views N] [--profile FILE]`: labelled office scenes.
int RunSynth(const Args& args);
/// `affmap info FILE`: what a cloud file holds, or why it is refused.
int RunInfo(const Args& args);
/// `affmap train --scenes DIR... --out MODEL [--folds K]`.
int RunTrain(const Args& args);
/// `affmap train-grouping --scenes DIR... --out FILE`: the learned grouping's pair model.
int RunTrainGrouping(const Args& args);
/// `affmap eval --scenes DIR... --model MODEL`.
int RunEval(const Args& args);
/// `affmap predict --scene DIR [--model MODEL] --out FILE`.
int RunPredict(const Args& args);
/// `affmap blockers --scenes DIR...`: the objects blocking each push the labels block (CSV).
int RunBlockers(const Args& args);
/// `affmap demo [--out DIR]`: synth one scene, predict it with the default model, summarise.
int RunDemo(const Args& args);

}  // namespace affmap::cli
