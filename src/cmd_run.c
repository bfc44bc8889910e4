/* cmd_run.c - placeholder until the issue for `modal run` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_run_usage[] = "usage: modal run params.ini [options]\n(not built yet)\n";

int cmd_run(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'run' is not built yet");
}
