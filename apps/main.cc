// o4a: the command-line tool. Thin subcommands over the libraries; every exception is caught
// here, printed as one line and mapped to an exit code of exit_codes.h.
#include <yaml-cpp/exceptions.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <new>
#include <opencv2/core.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "o4a/core/errors.h"
#include "o4a/core/temp_files.h"

namespace {

int Fail(int code, const std::string& what) {
  std::cerr << "o4a: error: " << what << "\n";
  return code;
}

// One line: CLI11's own messages may span several.
std::string OneLine(std::string text) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace o4a::app;
  o4a::InstallTempFileCleanup();
  CLI::App app{
      "o4a — One-4-All neural potential fields for image-goal navigation, and an offline\n"
      "toolkit that audits what was learned against ground-truth maps.\n"
      "Built-in maps: `o4a maps list`. Every subcommand has --help.\n"
      "Exit codes: 0 ok, 1 internal error, 2 bad input, 3 numerical failure, 4 I/O error,\n"
      "130/143 interrupted (SIGINT/SIGTERM)."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");
  o4a::app::AddMapsCommands(app);
  o4a::app::AddRenderCommand(app);
  o4a::app::AddCollectCommand(app);
  o4a::app::AddImportCommand(app);
  o4a::app::AddTrainCommands(app);
  o4a::app::AddGraphCommands(app);
  o4a::app::AddNavigateCommands(app);
  o4a::app::AddAuditCommands(app);
  o4a::app::AddTopologyCommand(app);
  o4a::app::AddPointsCommands(app);
  o4a::app::AddDemoCommand(app);
  o4a::app::AddVersionCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all
    return Fail(kExitBadInput, OneLine(e.what()) + " (see --help)");
  } catch (const o4a::InputError& e) {
    return Fail(kExitBadInput, e.what());
  } catch (const YAML::Exception& e) {  // readers wrap these; one that slips through is still input
    return Fail(kExitBadInput, std::string("YAML: ") + e.what());
  } catch (const cv::Exception& e) {  // OpenCV refuses data (image size, format) it cannot handle
    return Fail(kExitBadInput, "OpenCV: " + OneLine(e.what()));
  } catch (const o4a::NumericalError& e) {  // nav::NumericalError, CGAL failures
    return Fail(kExitNumerical, std::string("numerical failure: ") + e.what());
  } catch (const o4a::IoError& e) {
    return Fail(kExitIo, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return Fail(kExitIo, e.what());
  } catch (const std::ios_base::failure& e) {
    return Fail(kExitIo, e.what());
  } catch (const std::bad_alloc&) {
    return Fail(kExitInternal, "out of memory");
  } catch (const std::exception& e) {  // torch's c10::Error among others
    return Fail(kExitInternal, "internal error: " + OneLine(e.what()));
  } catch (...) {
    return Fail(kExitInternal, "internal error: unknown exception");
  }
  return kExitOk;
}
