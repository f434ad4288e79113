// SPDX-License-Identifier: MIT
// `chute-cli reproduce ...` (argv[0] is "reproduce"). Returns the process exit code.
#pragma once

int reproduceMain(int argc, char** argv);
