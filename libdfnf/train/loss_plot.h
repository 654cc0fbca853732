#pragma once
/// \file
/// The loss-curve picture beside every checkpoint: training and validation loss per epoch on
/// a log scale, with the validation metric (RMS angle or recall) in the title.
#include <string>
#include <vector>

#include "nn/checkpoint.h"

namespace dfnf {

/// Writes a 720×420 PNG. Nothing is drawn for an empty history but the axes.
void write_loss_plot(const std::string& path, const std::vector<EpochMetrics>& history, const std::string& title);

}  // namespace dfnf
