/* powertrain: the command-line tool over libpowertrain's public API.
 *
 *   powertrain                 the built-in default study (the README demo)
 *   powertrain --version       library version
 *   powertrain list            built-in components and cycles
 *   powertrain check FILE...   validate JSON files and say what each is
 *   powertrain perf FILE       top speed, gradeability, 0-100 km/h per drive mode
 *   powertrain sim VEHICLE.json --cycle NAME|FILE [--dt S]   forward simulation of a cycle
 *   powertrain cycle VEHICLE.json --cycle NAME|FILE   backward drive-cycle simulation
 *   powertrain ftp VEHICLE.json                    EPA's FTP-75 with its cold start, bags and composite
 *   powertrain dp VEHICLE.json --cycle NAME|FILE   optimal energy management (DP or ECMS)
 *   powertrain sweep STUDY.json                    sizing study (HF sweep with DP)
 *   powertrain spec SPEC.json                      the vehicle a spec sheet builds, and its defaults
 *   powertrain batch VEHICLE... --cycle NAME|FILE  every vehicle on every cycle, on all cores
 *
 * Every subcommand takes --json to print its result as one JSON object. */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include <powertrain.h>

#include "commands.h"
#include "usage.h"
#include "out.h"

static void usage(FILE *f)
{
    fputs("usage: powertrain [--json] [COMMAND [ARGS]]\n"
          "\n"
          "commands:\n"
          "  (none)           run the built-in default study\n"
          "  --version        print the library version\n"
          "  list [KIND]      list built-in entries (of one kind: engine, motor, cycle, ...)\n"
          "  check FILE|NAME...  validate JSON files or built-ins, describe them by their\n"
          "                   key figures and warn of values likely in the wrong unit\n"
          "  show NAME        print a built-in entry's document (to copy and edit)\n"
          "  perf FILE [--mode electric|engine|hybrid] [--ignore-adhesion]\n"
          "                   top speed, gradeability, 0-100 km/h per drive mode,\n"
          "                   component matching and the check against \"targets\"\n"
          "  sim VEHICLE.json --cycle NAME|FILE [--dt S] [--soc0 X] [--csv F] [--svg F]\n"
          "                   forward (dynamic) simulation of a drive cycle\n"
          "  fmu VEHICLE.json -o FILE.fmu [--fmi 3|2] [--step S]   the vehicle as an FMI co-simulation FMU\n"
          "  cycle VEHICLE.json --cycle NAME|FILE [--csv SERIES.csv] [--charge-sustaining] [--range] [--soc0 X]\n"
          "                   backward drive-cycle simulation: fuel, electric energy, SOC, energy audit\n"
          "  ftp VEHICLE.json [--engine-temp C] [--ambient C] [--soak S] [--soc0 X]\n"
          "                   EPA's FTP-75 with its cold start: bags 1-3 and the 0.43/0.57 composite\n"
          "  dp VEHICLE.json --cycle NAME|FILE [--soc-points N] [--split-points N] [--soc0 X] [--threads N] [--ecms]\n"
          "                   optimal energy management by dynamic programming (or ECMS)\n"
          "  sweep STUDY.json [--threads N]\n"
          "                   sizing study: hybridization-factor sweep with DP, segments, sensitivity\n"
          "  spec SPEC.json   the powertrain document a spec sheet builds (and the defaults it chose);\n"
          "                   a spec sheet file is accepted wherever a vehicle is\n"
          "  batch VEHICLE... --cycle NAME|FILE [--cycle ...] [--threads N] [--csv FILE]\n"
          "                   every vehicle on every cycle (backward), on all cores: one row per run\n"
          "  help             this text; COMMAND --help: that command's usage\n"
          "\n"
          "options:\n"
          "  --json           print the result as one JSON object on stdout\n",
          f);
}

int cli_fail(const cli_opts *o, int status, const char *context)
{
    if (o->json) {
        /* the envelope of a failure: "error" in place of "input" and "result" */
        cli_json j;
        cli_json_begin(&j, stdout);
        cli_json_bool(&j, "ok", false);
        cli_json_str(&j, "command", o->command);
        cli_json_open(&j, "error", '{');
        cli_json_str(&j, "status", pt_status_name((pt_status)status));
        cli_json_str(&j, "message", pt_last_error());
        if (context) cli_json_str(&j, "context", context);
        cli_json_close(&j, '}');
        cli_warnings_json(&j);
        cli_json_end(&j);
    }
    /* the file's name once: the library's file readers already start their
     * messages with it */
    const char *msg = pt_last_error();
    size_t n = context ? strlen(context) : 0;
    bool named = context && strncmp(msg, context, n) == 0 && msg[n] == ':';
    if (context && !named) fprintf(stderr, "powertrain: %s: %s\n", context, msg);
    else fprintf(stderr, "powertrain: %s\n", msg);
    return 1;
}

int main(int argc, char **argv)
{
    cli_opts o = {false, "demo"};
    char *args[256];
    int n = 0;
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--json") == 0) o.json = true;
        else if (n < 256) args[n++] = argv[i];
    }
    cli_warnings_quiet(o.json);
    if (n == 0) return cmd_demo(&o);
    const char *cmd = args[0];
    o.command = strcmp(cmd, "--version") == 0 ? "version" : cmd;
    /* COMMAND --help (or -h) anywhere: that command's usage, exit 0 */
    for (int i = 1; i < n; ++i)
        if ((strcmp(args[i], "--help") == 0 || strcmp(args[i], "-h") == 0) && cli_usage(stdout, cmd)) return 0;
    if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "version") == 0) return cmd_version(&o);
    if (strcmp(cmd, "list") == 0) return cmd_list(&o, n - 1, args + 1);
    if (strcmp(cmd, "check") == 0) return cmd_check(&o, n - 1, args + 1);
    if (strcmp(cmd, "show") == 0) return cmd_show(&o, n - 1, args + 1);
    if (strcmp(cmd, "perf") == 0) return cmd_perf(&o, n - 1, args + 1);
    if (strcmp(cmd, "sim") == 0) return cmd_sim(&o, n - 1, args + 1);
    if (strcmp(cmd, "fmu") == 0) return cmd_fmu(&o, n - 1, args + 1);
    if (strcmp(cmd, "cycle") == 0) return cmd_cycle(&o, n - 1, args + 1);
    if (strcmp(cmd, "ftp") == 0) return cmd_ftp(&o, n - 1, args + 1);
    if (strcmp(cmd, "dp") == 0) return cmd_dp(&o, n - 1, args + 1);
    if (strcmp(cmd, "sweep") == 0) return cmd_sweep(&o, n - 1, args + 1);
    if (strcmp(cmd, "spec") == 0) return cmd_spec(&o, n - 1, args + 1);
    if (strcmp(cmd, "batch") == 0) return cmd_batch(&o, n - 1, args + 1);
    if (strcmp(cmd, "help") == 0 || strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "powertrain: unknown command '%s'\n", cmd);
    usage(stderr);
    return 2;
}
