/* cmd_comfort.c - placeholder until the issue for `modal comfort` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_comfort_usage[] = "usage: modal comfort params.ini [options]\n(not built yet)\n";

int cmd_comfort(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'comfort' is not built yet");
}
