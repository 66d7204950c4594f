/* Writing result files: see results.h. */
#include "harness/results.h"

#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness/outpath.h"
#include "harness/provenance.h"
#include "harness/run.h"

extern char **environ;

enum err_status results_mkdir(const char *folder, struct err *e)
{
    char path[1024];
    if (snprintf(path, sizeof path, "%s", folder) >= (int)sizeof path)
        return err_set(e, ERR_USAGE, "folder name too long: '%s'", folder);
    for (char *p = path + 1;; p++) {
        char c = *p;
        if (c == '/' || c == '\0') {
            *p = '\0';
            if (mkdir(path, 0777) != 0 && errno != EEXIST)
                return err_set(e, ERR_IO, "cannot create folder '%s': %s", path,
                               strerror(errno));
            *p = c;
        }
        if (c == '\0')
            break;
    }
    return ERR_OK;
}

enum err_status results_open(struct results_file *rf, const char *dir, const char *name,
                             struct err *e)
{
    memset(rf, 0, sizeof *rf);
    if (snprintf(rf->path, sizeof rf->path, "%s/%s", dir, name) >= (int)sizeof rf->path)
        return err_set(e, ERR_USAGE, "path too long: '%s/%s'", dir, name);
    int fd = outpath_temp(rf->path, rf->tmp_path, sizeof rf->tmp_path);
    if (fd < 0)
        return err_set(e, ERR_IO, "cannot write '%s': cannot create a file beside it: %s",
                       rf->path, strerror(errno));
    rf->f = fdopen(fd, "w");
    if (!rf->f) {
        int err = errno;
        close(fd);
        remove(rf->tmp_path);
        return err_set(e, ERR_IO, "cannot write '%s': %s", rf->path, strerror(err));
    }
    return ERR_OK;
}

enum err_status results_close(struct results_file *rf, struct err *e)
{
    int bad = ferror(rf->f);
    bad |= fclose(rf->f) != 0;
    rf->f = NULL;
    if (bad) {
        remove(rf->tmp_path);
        return err_set(e, ERR_IO, "writing '%s' failed", rf->path);
    }
    if (rename(rf->tmp_path, rf->path) != 0) {
        int err = errno;
        remove(rf->tmp_path);
        return err_set(e, ERR_IO, "cannot rename to '%s': %s", rf->path, strerror(err));
    }
    return ERR_OK;
}

void results_abandon(struct results_file *rf)
{
    if (rf->f)
        fclose(rf->f);
    rf->f = NULL;
    remove(rf->tmp_path);
}

enum err_status results_csv_open(struct results_file *rf, const char *dir, const char *name,
                                 const char *header, struct err *e)
{
    enum err_status st = results_open(rf, dir, name, e);
    if (st != ERR_OK)
        return st;
    struct provenance p;
    char line[1024];
    provenance_get(&p);
    provenance_line(&p, line, sizeof line);
    fprintf(rf->f, "# %s\n%s\n", line, header);
    return ERR_OK;
}

void results_json_number_or_null(cJSON *j, const char *key, double v)
{
    if (v >= 0.0 && isfinite(v))
        cJSON_AddNumberToObject(j, key, v);
    else
        cJSON_AddNullToObject(j, key);
}

char *results_read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 14, n = 0;
    char *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0;) {
        n += got;
        if (n + 1 == cap) {
            char *bigger = realloc(buf, cap * 2);
            if (!bigger) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = bigger;
            cap *= 2;
        }
    }
    int failed = !buf ? ENOMEM : ferror(f) ? EIO : 0;
    fclose(f);
    if (failed) {
        free(buf);
        errno = failed;
        return NULL;
    }
    buf[n] = '\0';
    return buf;
}

enum err_status results_json_write(const char *dir, const char *name, cJSON *j, struct err *e)
{
    struct results_file rf;
    enum err_status st = results_open(&rf, dir, name, e);
    if (st != ERR_OK)
        return st;
    if (!cJSON_GetObjectItem(j, "schema_version"))
        cJSON_AddNumberToObject(j, "schema_version", RESULTS_SCHEMA_VERSION);
    if (!cJSON_GetObjectItem(j, "provenance"))
        cJSON_AddItemToObject(j, "provenance", run_provenance_json());
    run_print_json(j, rf.f);
    return results_close(&rf, e);
}

/* Runs gnuplot on script (a name in dir) with dir as its working folder, so
 * that scripts name their data and outputs relative to their own folder and
 * no path a user gave ever appears inside a script. Its output goes to our
 * stderr. */
static enum err_status run_gnuplot(const char *dir, const char *script, struct err *e)
{
    char *argv[] = {"gnuplot", (char *)script, NULL};
    pid_t pid;
    posix_spawn_file_actions_t actions;
    if (posix_spawn_file_actions_init(&actions) != 0)
        return err_set(e, ERR_NOMEM, "cannot run gnuplot: out of memory");
    int rc = posix_spawn_file_actions_addchdir_np(&actions, dir);
    if (rc == 0)
        rc = posix_spawnp(&pid, "gnuplot", &actions, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        return err_set(e, ERR_EXTERNAL, "cannot run gnuplot: %s (install gnuplot-nox: make deps)",
                       strerror(rc));
    int status;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return err_set(e, ERR_EXTERNAL, "gnuplot failed on '%s'", script);
    return ERR_OK;
}

enum err_status results_plot(const char *dir, const char *stem, const char *datafile,
                             const char *body, struct err *e)
{
    static const struct {
        const char *ext, *terminal;
    } outputs[] = {
        {"png", "pngcairo size 1000,650 enhanced font 'Sans,11'"},
        {"svg", "svg size 1000,650 enhanced font 'Sans,11' background '#ffffff'"},
    };
    char name[256];
    snprintf(name, sizeof name, "%s.gp", stem);
    struct results_file gp;
    enum err_status st = results_open(&gp, dir, name, e);
    if (st != ERR_OK)
        return st;
    struct provenance p;
    char line[1024];
    provenance_get(&p);
    provenance_line(&p, line, sizeof line);
    /* The script plots to whatever terminal and output the caller sets, so
     * one script serves the PNG and the SVG and a user can rerun it. */
    fprintf(gp.f,
            "# %s\n# run in this folder: gnuplot -e \"set terminal pngcairo; set output "
            "'x.png'\" %s\n",
            line, name);
    fprintf(gp.f, "datafile = '%s'\n%s\n", datafile, body);
    st = results_close(&gp, e);
    for (size_t i = 0; st == ERR_OK && i < sizeof outputs / sizeof outputs[0]; i++) {
        /* gnuplot opens its output by name: it writes into a private folder
         * (outpath_temp_folder) named relative to dir, like every name
         * inside a script, and the plot is renamed into place. */
        char out[1100], tmp_dir[1200], tmp[1400], wrapper_name[300];
        snprintf(out, sizeof out, "%s/%s.%s", dir, stem, outputs[i].ext);
        if (!outpath_temp_folder(out, tmp_dir, sizeof tmp_dir, tmp, sizeof tmp)) {
            st = err_set(e, ERR_IO, "cannot write '%s': cannot create a folder beside it: %s",
                         out, strerror(errno));
            break;
        }
        const char *tmp_name = tmp + strlen(dir) + 1; /* relative to dir */
        snprintf(wrapper_name, sizeof wrapper_name, "%s.%s.run.gp", stem, outputs[i].ext);
        struct results_file w;
        st = results_open(&w, dir, wrapper_name, e);
        if (st == ERR_OK) {
            fprintf(w.f, "set terminal %s\nset output '%s'\nload '%s'\nset output\n",
                    outputs[i].terminal, tmp_name, name);
            st = results_close(&w, e);
            if (st == ERR_OK)
                st = run_gnuplot(dir, wrapper_name, e);
            remove(w.path);
        }
        if (st == ERR_OK && outpath_publish(tmp, tmp_dir, out) != 0)
            st = err_set(e, ERR_IO, "cannot rename to '%s': %s", out, strerror(errno));
        else if (st != ERR_OK)
            outpath_discard(tmp, tmp_dir);
    }
    return st;
}
