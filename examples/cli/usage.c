/* The usage text of every subcommand, in one place: printed on a usage
 * error (stderr, exit 2) and by COMMAND --help (stdout, exit 0). */
#include "usage.h"

#include <string.h>

static const struct {
    const char *command, *text;
} texts[] = {
    {"list",
     "usage: powertrain list [KIND] [--json]\n"
          "  the built-in components, vehicles and drive cycles with a summary each;\n"
          "  KIND (engine, motor, battery, gearbox, cycle, powertrain, ...) lists that kind only\n"},
    {"check",
     "usage: powertrain check FILE|NAME|DOCUMENT...\n"
          "  validates each document (a file, a built-in name or inline JSON) and describes it by its key figures;\n"
          "  warns of values likely in the wrong unit\n"},
    {"perf",
     "usage: powertrain perf VEHICLE.json [--json] [--mode electric|engine|hybrid] [--ignore-adhesion] [--svg FILE]\n"},
    {"sim",
     "usage: powertrain sim VEHICLE.json --cycle NAME|FILE [--dt S] [--soc0 X] [--csv SERIES.csv] [--svg FILE] [--json]\n"},
    {"fmu",
     "usage: powertrain fmu VEHICLE.json|NAME -o FILE.fmu [--fmi 3|2] [--step S] [--model-description] [--json]\n"
          "  --fmi      FMI version of the FMU: 3 (default) or 2\n"
          "  --step S   communication step, s (default 0.01); the internal step is the largest <= 10 ms dividing it\n"
          "  --model-description  print the modelDescription.xml (with or without -o)\n"},
    {"cycle",
     "usage: powertrain cycle VEHICLE.json --cycle NAME|FILE [--json] [--csv SERIES.csv] "
          "[--charge-sustaining] [--range] [--soc0 X] [--svg FILE]\n"},
    {"ftp",
     "usage: powertrain ftp VEHICLE.json [--engine-temp C] [--ambient C] [--soak S] [--soc0 X] [--json]\n"
          "  EPA's FTP-75 (40 CFR 600.113) on the built-in UDDS: bag 1 from a cold start, bag 2, the soak\n"
          "  with the engine off, bag 3 (hot start), and the composite 0.43 (bags 1+2) + 0.57 (bags 3+2)\n"
          "  --engine-temp  the soak temperature of the cold start, C (default 25; EPA: 20-30)\n"
          "  --ambient      the ambient temperature, C (default 25)\n"
          "  --soak         the soak before bag 3, s (default 600)\n"
          "  --soc0         initial SOC of a hybrid (default: the strategy's)\n"},
    {"dp",
     "usage: powertrain dp VEHICLE.json --cycle NAME|FILE [--json] [--soc-points N] [--split-points N]\n"
          "                     [--soc0 X] [--soc-min X] [--soc-max X] [--final-min X] [--final-max X]\n"
          "                     [--final-tolerance X] [--soc-correction-eff E]\n"
          "                     [--gear G] [--start-fuel G] [--shift-cost G] [--threads N] [--ecms] [--trajectory]\n"
          "                     [--ecms-tolerance X] [--ecms-s-max S] [--ecms-feedback KP]\n"
          "  --cycle        a built-in cycle name (powertrain list) or a cycle file (.csv or JSON)\n"
          "  --soc-points   SOC grid nodes (default 61); --split-points: control grid nodes (default 21)\n"
          "  --soc0         initial SOC (default: the middle of the SOC bounds); the final window\n"
          "                 defaults to SOC_N = SOC_0 (free without an engine)\n"
          "  --final-tolerance  half-width of that window (or of --final-min = --final-max), SOC\n"
          "                 (default 0.001, whatever the grid)\n"
          "  --soc-correction-eff  efficiency of the SOC-corrected fuel: fuel - dE_stored / (eff LHV)\n"
          "                 (default: the run's mean engine efficiency)\n"
          "  --gear         0 every gear is a control (default), k gear k only, -1 preselected per split\n"
          "  --start-fuel   fuel of one engine start, g: the DP prices starts (default: the vehicle's\n"
          "                 engine_start_fuel_g; 0 turns it off)\n"
          "  --shift-cost   equivalent fuel of one gear change, g: the DP prices shifts (default 0)\n"
          "  --threads      threads for the precomputation and the solve (default 1)\n"
          "  --ecms         ECMS with the equivalence factor found for charge-sustaining operation\n"
          "  --ecms-tolerance  with --ecms: |SOC_N - target| accepted as charge-sustaining (default 0.002)\n"
          "  --ecms-s-max   with --ecms: the largest equivalence factor searched (default 20)\n"
          "  --ecms-feedback  with --ecms: SOC feedback kp >= 0, s_k = s + kp (target - SOC_k) (default 0);\n"
          "                 e.g. 10 when the final SOC jumps across the window (long cruises)\n"
          "  --trajectory   with --json: the SOC, split, gear, fuel and mode of every step\n"
          "  --svg FILE     chart of the optimal trajectory: speed, SOC and operating modes\n"
          "  --svg-engine FILE  the engine's operating points over its full-load curve and best line\n"},
    {"sweep",
     "usage: powertrain sweep STUDY.json [--json] [--threads N] [--svg-hf FILE] [--svg-sensitivity FILE]\n"
          "  STUDY.json  a study document (docs/json.md \"study\")\n"
          "  --threads   configurations solved at a time (default: the document's dp.threads, else 1)\n"
          "  --svg-hf F  fuel against the hybridization factor, each sweep relative to its best (Fig. 7)\n"
          "  --svg-sensitivity F  bars of the fuel change per 10 % of each parameter (Fig. 14)\n"},
    {"show",
     "usage: powertrain show NAME\n"
          "  prints the document of a built-in entry (powertrain list names them): JSON, or CSV for a cycle\n"},
    {"batch",
     "usage: powertrain batch VEHICLE... --cycle NAME|FILE [--cycle NAME|FILE ...] [--threads N] [--json | --csv FILE]\n"
          "  runs every vehicle (a file, spec sheet or built-in name) on every cycle by the backward\n"
          "  simulation, on worker threads; one row per run: fuel, electric energy, final SOC, misses;\n"
          "  a run that fails is a row with its status and message, the others go on\n"
          "  --threads   worker threads (default 0: one per core)\n"
          "  --csv FILE  the table as CSV into FILE ('-': stdout)\n"},
    {"spec",
     "usage: powertrain spec SPEC.json [--json]\n"
          "  the powertrain document a spec sheet builds (docs/json.md \"spec_sheet\"), with the defaults it chose;\n"
          "  a spec sheet is accepted wherever a vehicle is\n"},
    {"version",
     "usage: powertrain --version [--json]\n"},
};

bool cli_usage(FILE *f, const char *command)
{
    for (size_t k = 0; k < sizeof texts / sizeof *texts; ++k)
        if (strcmp(texts[k].command, command) == 0) {
            fputs(texts[k].text, f);
            return true;
        }
    return false;
}

void cli_print_commands(FILE *f)
{
    for (size_t k = 0; k < sizeof texts / sizeof *texts; ++k)
        if (strcmp(texts[k].command, "version") != 0) fprintf(f, "%s%s", k ? " | " : "", texts[k].command);
}
