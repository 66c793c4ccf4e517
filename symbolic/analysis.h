// The whole symbolic identifiability analysis of a model, step by step as in the seed
// paper: regressors -> harmonic normal form -> modulation -> block decomposition ->
// exact identifiability -> invariance -> grid conditions, with the integral criterion
// (the Gramian) computed alongside as an independent check of the rank.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "symbolic/decomposition.h"
#include "symbolic/gramian.h"
#include "symbolic/grid_conditions.h"
#include "symbolic/identifiability.h"
#include "symbolic/invariance.h"

namespace harmonid::symbolic {

struct AnalysisOptions {
  std::map<std::string, double> fix;  ///< fixed angle -> degrees
  /// constant -> value replacing the written one (--set): the analysis stays symbolic in the
  /// constants, and only the invariance conditions' zeros at the constants' values use it.
  std::map<std::string, double> set;
  unsigned seed = 1;       ///< for the witness points of the grid conditions
  bool conditions = true;  ///< degenerate_when
  bool grid = true;        ///< minimum distinct values
};

/// One term of a regressor's normal form over the program angles.
struct HarmonicTerm {
  std::size_t channel = 0;
  HarmonicKey key;    ///< over Problem::program
  GiNaC::ex coefficient;  ///< in the constants and free fixed angles
};

struct ParameterAnalysis {
  std::vector<HarmonicTerm> harmonics;
  std::vector<std::size_t> modulated_by;  ///< angle indices, declaration order
  bool identifiable = false;
  std::optional<std::size_t> block;
};

struct Analysis {
  const Model* model = nullptr;
  AnalysisOptions options;
  Problem problem;
  CoefficientMatrix matrix;
  std::vector<ParameterAnalysis> parameters;
  std::vector<Block> blocks;
  Identifiability identifiability;
  bool interest_identifiable = false;
  std::vector<Invariance> invariance;
  GridConditions grid;
  Gramian gramian;
  double seconds = 0;  ///< wall time of the analysis
};

/// Runs the analysis. `model` must outlive the result. Throws InputError for bad options.
Analysis analyze(const Model& model, const AnalysisOptions& options = {});

}  // namespace harmonid::symbolic
