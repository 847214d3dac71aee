// servowalk: the command line (servowalk/app/command_line.hpp).
#include "servowalk/app/command_line.hpp"

int main(int argc, char** argv) {
  return servowalk::app::runCommandLine(argc, argv, servowalk::app::SelfInvocation{});
}
