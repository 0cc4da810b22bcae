/* cmd_track.c - placeholder */
#include "cli.h"
int cmd_track(int argc, char **argv) {
  (void)argc, (void)argv;
  return cli_usage_error("track: not yet");
}
