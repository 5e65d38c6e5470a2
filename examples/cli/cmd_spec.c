/* powertrain spec FILE: the powertrain document a spec sheet builds
 * (pt_spec_to_powertrain_json), with the defaults it chose. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "commands.h"
#include "load.h"
#include "out.h"

int cmd_spec(const cli_opts *o, int argc, char **argv)
{
    if (argc != 1) {
        fputs("usage: powertrain spec SPEC.json\n", stderr);
        return 2;
    }
    char *text = NULL;
    size_t len = 0, needed = 0;
    if (cli_read_file(&text, &len, argv[0]) != 0) {
        fprintf(stderr, "powertrain: %s: cannot read the file\n", argv[0]);
        return 1;
    }
    pt_status s = pt_spec_to_powertrain_json(NULL, 0, &needed, text, len);
    char *doc = s == PT_E_BUFFER_TOO_SMALL ? malloc(needed) : NULL;
    if (doc) s = pt_spec_to_powertrain_json(doc, needed, NULL, text, len);
    free(text);
    if (s != PT_OK) {
        free(doc);
        return cli_fail(o, s, argv[0]);
    }
    /* the document is one JSON object; without --json the defaults are
     * repeated on stderr for the reader */
    if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "spec_sheet", argv[0]);
        cli_envelope_result(&j);
        cli_json_raw(&j, "powertrain", doc);
        cli_envelope_end(&j);
        free(doc);
        return 0;
    }
    fputs(doc, stdout);
    fputc('\n', stdout);
    {
        const char *p = strstr(doc, "\"defaults_notes\"");
        if (p) fprintf(stderr, "defaults chosen (also in \"defaults_notes\"):%s\n", p + strlen("\"defaults_notes\":"));
    }
    free(doc);
    return 0;
}
