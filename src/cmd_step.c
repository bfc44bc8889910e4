/* cmd_step.c - placeholder until the issue for `modal step` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_step_usage[] = "usage: modal step params.ini [options]\n(not built yet)\n";

int cmd_step(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'step' is not built yet");
}
