// wbc-codegen: URDF + robot configuration -> generated model header.
//
//   wbc-codegen generate --urdf FILE [--config FILE] --name NAME --out DIR
//   wbc-codegen probe --urdf FILE [--config FILE] --states FILE.json [--work DIR]
//   wbc-codegen joints --urdf FILE [--config FILE]
//
// Errors go to stderr as "file:line: element: message", exit code 1; usage
// errors exit 2.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "codegen/generator/emit_cpp.hpp"
#include "codegen/generator/probe.hpp"
#include "codegen/model/error.hpp"

namespace {

using namespace wbc::codegen;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, 0, "(file)", "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int Usage() {
  std::cerr << "usage:\n"
               "  wbc-codegen generate --urdf FILE [--config FILE] --name NAME --out DIR\n"
               "  wbc-codegen probe --urdf FILE [--config FILE] --states FILE.json [--work DIR]\n"
               "  wbc-codegen joints --urdf FILE [--config FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage();
  const std::string verb = argv[1];
  std::map<std::string, std::string> args;
  for (int i = 2; i < argc; ++i) {
    const std::string key = argv[i];
    if (key.rfind("--", 0) != 0 || i + 1 >= argc) return Usage();
    args[key.substr(2)] = argv[++i];
  }
  if (!args.count("urdf")) return Usage();
  try {
    const UrdfRobot urdf = ParseUrdfFile(args["urdf"]);
    RobotConfig config;
    const bool has_config = args.count("config") > 0;
    if (has_config) config = ParseRobotConfigFile(args["config"]);
    const RobotModel model = BuildRobotModel(urdf, has_config ? &config : nullptr);
    std::vector<std::string> contents = {ReadFile(args["urdf"])};
    std::string inputs = std::filesystem::path(args["urdf"]).filename().string();
    if (has_config) {
      contents.push_back(GeneratorRelevantText(ReadFile(args["config"])));
      inputs += " and " + std::filesystem::path(args["config"]).filename().string();
    }
    EmitOptions options{args.count("name") ? args["name"] : Identifier(model.name),
                        HashInputs(contents), inputs};
    if (verb == "generate") {
      if (!args.count("out")) return Usage();
      std::filesystem::create_directories(args["out"]);
      const std::string path = args["out"] + "/" + options.name + "_model.hpp";
      const std::string text = EmitModelHeader(model, options);
      // Rewrite only on change, so builds that depend on it stay incremental.
      bool same = false;
      if (std::filesystem::exists(path)) same = ReadFile(path) == text;
      if (!same) std::ofstream(path, std::ios::binary) << text;
      std::cout << path << "\n";
      return 0;
    }
    if (verb == "joints") {
      for (int j = 0; j < model.num_joints(); ++j) {
        std::cout << j << " " << model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])].joint_name << "\n";
      }
      return 0;
    }
    if (verb == "probe") {
      if (!args.count("states")) return Usage();
      options.name = "probe";
      return RunProbe(model, EmitModelHeader(model, options), options.input_hash, args["states"],
                      args.count("work") ? args["work"] : "");
    }
    return Usage();
  } catch (const std::exception& e) {
    std::cerr << "wbc-codegen: " << e.what() << "\n";
    return 1;
  }
}
