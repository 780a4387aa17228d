#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace takt::cli {

struct ModalOptions {
  std::vector<std::string> data;
};

/// `takt modal DATA.csv [MORE.csv …]` (columns t,z): natural frequency and damping from impacts.
CLI::App* add_modal(CLI::App& app, ModalOptions& options);
int run_modal(const ModalOptions& options);

}  // namespace takt::cli
