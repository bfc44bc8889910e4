/* cmds.h - every `modal` command: entry point and usage text.
 * A command gets argv after the command name (argv[0] is the command name)
 * and returns the process exit status (0, 1 internal, 2 bad input) or
 * CLI_DONE (cli.h) after --help. */
#ifndef MODAL_CMDS_H
#define MODAL_CMDS_H

/* The whole tool, argv as main gets it; returns the exit status.  It never
 * exits and keeps no state between calls, so it may run many times in one
 * process (the command-line fuzz target does). */
int modal_main(int argc, char **argv);
/* The process's entry (src/modal.c): as modal_main, but the process exits
 * next, so a signal after the command has finished is discarded. */
int modal_main_exit(int argc, char **argv);

#define MODAL_DECLARE_CMD(name) \
    int cmd_##name(int argc, char **argv); \
    extern const char cmd_##name##_usage[];

MODAL_DECLARE_CMD(modes)
MODAL_DECLARE_CMD(static)
MODAL_DECLARE_CMD(matrices)
MODAL_DECLARE_CMD(shapes)
MODAL_DECLARE_CMD(defaults)
MODAL_DECLARE_CMD(frf)
MODAL_DECLARE_CMD(comfort)
MODAL_DECLARE_CMD(ride)
MODAL_DECLARE_CMD(step)
MODAL_DECLARE_CMD(run)
MODAL_DECLARE_CMD(plot)
MODAL_DECLARE_CMD(report)
MODAL_DECLARE_CMD(sweep)
MODAL_DECLARE_CMD(optimize)
MODAL_DECLARE_CMD(compare)

#endif
