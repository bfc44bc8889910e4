/* cmd_plot.c - placeholder until the issue for `modal plot` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_plot_usage[] = "usage: modal plot params.ini [options]\n(not built yet)\n";

int cmd_plot(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'plot' is not built yet");
}
