#include "strict_json.hpp"

#include <sys/wait.h>

#include <cstdio>

namespace servowalk::testing {

namespace {

// Runs `command` through the shell; its output (stdout and stderr) when it does not exit 0.
std::string failureOf(const std::string& name, const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    return name + ": cannot start\n";
  }
  std::string output;
  char buffer[512];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) {
    output.append(buffer, n);
  }
  const int status = pclose(pipe);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    return "";
  }
  return name + " (status " + std::to_string(status) + "): " + output;
}

}  // namespace

std::string strictJsonProblems(const std::filesystem::path& file) {
  const std::string path = file.string();
  if (path.find('\'') != std::string::npos) {
    return "strictJsonProblems: a path with a single quote: " + path + "\n";
  }
  const std::string quoted = "'" + path + "'";
  return failureOf("python3",
                   "/usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]), "
                   "parse_constant=lambda c: sys.exit(\"non-finite number \" + c))' " +
                       quoted) +
         failureOf("jq", "jq empty " + quoted);
}

}  // namespace servowalk::testing
