/* cmd_sweep.c - placeholder until the issue for `modal sweep` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_sweep_usage[] = "usage: modal sweep params.ini [options]\n(not built yet)\n";

int cmd_sweep(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'sweep' is not built yet");
}
