/* cmd_report.c - placeholder until the issue for `modal report` lands. */
#include "cli.h"
#include "cmds.h"

const char cmd_report_usage[] = "usage: modal report params.ini [options]\n(not built yet)\n";

int cmd_report(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    return cli_usage_error("'report' is not built yet");
}
