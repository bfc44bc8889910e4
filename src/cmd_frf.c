/* cmd_frf.c - placeholder until the issue for `modal frf` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_frf_usage[] = "usage: modal frf params.ini [options]\n(not built yet)\n";

int cmd_frf(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'frf' is not built yet");
}
