/* test_sh_repl.c: drives ./bladesh through a pseudo-terminal, as a user at
 * a terminal would: prompt and banner, results, an error and life after it,
 * continuation lines, tab completion of commands and keys, Ctrl-C at the
 * prompt and during an evaluation, Ctrl-D, the history file and its use in
 * the next session, `exit 3`, and an unwritable history file. Every read has
 * a timeout, so a broken shell fails the checks instead of hanging. Run from
 * the top directory (make check does). */
#define _GNU_SOURCE
#include "tlib.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#define WAIT_MS 5000
#define OUT_MAX (1 << 20)

typedef struct session {
	pid_t pid;
	int fd;
	char out[OUT_MAX];
	size_t len;    /* bytes read so far */
	size_t mark;   /* searches start here */
	int status;    /* exit status once reaped, else -1 */
} session;

static long now_ms(void)
{
	struct timespec ts;
	if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
		return 0;
	return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

/* Starts ./bladesh on a new pty with the given history file. */
static int start(session *s, const char *home, const char *hist)
{
	struct winsize ws = { .ws_row = 24, .ws_col = 200 };
	memset(s, 0, sizeof *s);
	s->status = -1;
	s->pid = forkpty(&s->fd, NULL, NULL, &ws);
	if (s->pid < 0)
		return -1;
	if (s->pid == 0) {
		if (setenv("HOME", home, 1) != 0 || setenv("BLADESH_HISTORY", hist, 1) != 0 ||
		    setenv("TERM", "vt100", 1) != 0)
			_exit(126);
		execl("./bladesh", "bladesh", (char *)NULL);
		_exit(127);
	}
	return 0;
}

/* Reads what is available within ms milliseconds; 0 on timeout/EOF. */
static int pump(session *s, int ms)
{
	struct pollfd p = { .fd = s->fd, .events = POLLIN };
	int r = poll(&p, 1, ms);
	if (r <= 0)
		return 0;
	if (s->len >= OUT_MAX)
		return 0;
	ssize_t n = read(s->fd, s->out + s->len, OUT_MAX - s->len);
	if (n <= 0)
		return 0;   /* EIO once the child has gone */
	s->len += (size_t)n;
	return 1;
}

static const char *find(session *s, const char *needle)
{
	return memmem(s->out + s->mark, s->len - s->mark, needle, strlen(needle));
}

/* Waits until needle appears after the mark; moves the mark past it. */
static int expect(session *s, const char *needle)
{
	long deadline = now_ms() + WAIT_MS;
	for (;;) {
		const char *hit = find(s, needle);
		if (hit) {
			s->mark = (size_t)(hit - s->out) + strlen(needle);
			return 1;
		}
		long left = deadline - now_ms();
		if (left <= 0 || (!pump(s, (int)left) && now_ms() >= deadline))
			return 0;
	}
}

/* Reads whatever comes within ms (to look for things that must not be). */
static void drain(session *s, int ms)
{
	long deadline = now_ms() + ms;
	while (now_ms() < deadline)
		if (!pump(s, (int)(deadline - now_ms())))
			break;
}

/* libedit prints its prompt before it puts the terminal in raw mode; a
 * Ctrl-D typed in between would be taken by the cooked line discipline.
 * So wait (bounded) until the terminal is raw before typing. */
static void wait_raw(session *s)
{
	long deadline = now_ms() + WAIT_MS;
	struct termios t;
	while (now_ms() < deadline && tcgetattr(s->fd, &t) == 0 && (t.c_lflag & ICANON))
		pump(s, 5);
}

/* Types keys at once (while a command runs the terminal is not raw). */
static int send_now(session *s, const char *keys)
{
	size_t n = strlen(keys);
	while (n > 0) {
		ssize_t w = write(s->fd, keys, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return 0;
		keys += w;
		n -= (size_t)w;
	}
	return 1;
}

/* Types keys at the prompt. */
static int send_keys(session *s, const char *keys)
{
	wait_raw(s);
	return send_now(s, keys);
}

/* Waits for the child to exit; returns its status, or -1 after killing it. */
static int finish(session *s)
{
	long deadline = now_ms() + WAIT_MS;
	int st;
	while (now_ms() < deadline) {
		pid_t r = waitpid(s->pid, &st, WNOHANG);
		if (r == s->pid) {
			drain(s, 50);
			close(s->fd);
			s->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
			return s->status;
		}
		pump(s, 20);
	}
	kill(s->pid, SIGKILL);
	if (waitpid(s->pid, &st, 0) < 0) {
		/* nothing more to do */
	}
	close(s->fd);
	return -1;
}

/* Types a line and waits for what it should print, then the next prompt. */
static int line_gives(session *s, const char *keys, const char *want)
{
	s->mark = s->len;
	return send_keys(s, keys) && expect(s, want) && expect(s, "bladesh> ");
}

static char *read_file(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	static char buf[65536];
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	buf[n] = '\0';
	if (fclose(f) != 0)
		return NULL;
	return buf;
}

static void first_session(const char *dir, const char *hist)
{
	session *s = calloc(1, sizeof *s);
	if (!CHECK(s && start(s, dir, hist) == 0, "repl-start"))
		return;
	CHECK(expect(s, "type 'help' for commands, Ctrl-D to quit"), "repl-banner");
	CHECK(expect(s, "bladesh> "), "repl-prompt");
	CHECK(line_gives(s, "set x [expr {6*7}]\r", "42\r\n"), "repl-result-printed");
	s->mark = s->len;
	CHECK(send_keys(s, "nosuchcmd 1 2\r") && expect(s, "<stdin>:") &&
	      expect(s, "bladesh> "), "repl-error-reported");
	CHECK(line_gives(s, "puts \"a[expr {$x-40}]b\"\r", "a2b"), "repl-goes-on-after-error");
	s->mark = s->len;
	CHECK(send_keys(s, "proc f {} {\r") && expect(s, "...> "), "repl-continuation-prompt");
	CHECK(send_keys(s, "return [expr {100+23}]\r") && expect(s, "...> "),
	      "repl-continuation-second-line");
	CHECK(send_keys(s, "}\r") && expect(s, "bladesh> "), "repl-continuation-done");
	CHECK(line_gives(s, "f\r", "123\r\n"), "repl-proc-from-continuation");
	CHECK(line_gives(s, "vers\t\r", "0.1.0\r\n"), "repl-complete-command");
	CHECK(line_gives(s, "help exit for\tmdoc\r", ".Ss \\&exit"), "repl-complete-key");
	s->mark = s->len;
	CHECK(send_keys(s, "garbage-typed-then-ctrl-c\x03") && expect(s, "bladesh> "),
	      "repl-ctrl-c-new-prompt");
	CHECK(line_gives(s, "version\r", "0.1.0\r\n") && !find(s, "<stdin>:"),
	      "repl-ctrl-c-discards-line");
	s->mark = s->len;
	/* wait for the echo of the Enter: the loop is about to run */
	CHECK(send_keys(s, "while 1 {}\r") && expect(s, "while 1 {}\r\n") &&
	      (drain(s, 300), send_now(s, "\x03")) &&
	      expect(s, "interrupted") && expect(s, "bladesh> "), "repl-ctrl-c-interrupts");
	CHECK(line_gives(s, "expr {2*500}\r", "1000\r\n"), "repl-works-after-interrupt");
	int st = send_keys(s, "\x04") ? finish(s) : -2;
	tlib_check(st == 0, "repl-ctrl-d-exits-0", "exit status %d; output after the mark: %.300s",
		   st, s->out + s->mark);
	char *h = read_file(hist);
	CHECK(h != NULL, "repl-history-written");
	CHECK(h && strstr(h, "set x [expr {6*7}]\n") && strstr(h, "expr {2*500}\n"),
	      "repl-history-holds-lines");
	CHECK(h && strstr(h, "proc f {} {\\nreturn [expr {100+23}]\\n}\n"),
	      "repl-history-multiline-entry");
	CHECK(h && !strstr(h, "garbage-typed"), "repl-history-no-interrupted-line");
	free(s);
}

static void second_session(const char *dir, const char *hist)
{
	session *s = calloc(1, sizeof *s);
	if (!CHECK(s && start(s, dir, hist) == 0, "repl-restart"))
		return;
	CHECK(expect(s, "bladesh> "), "repl-restart-prompt");
	/* Ctrl-P: the previous history entry, from the last session */
	CHECK(line_gives(s, "\x10\r", "1000\r\n"), "repl-history-recalled");
	CHECK(send_keys(s, "exit 3\r") && finish(s) == 3, "repl-exit-3");
	free(s);
}

static void unwritable_history(const char *dir)
{
	session *s = calloc(1, sizeof *s);
	if (!CHECK(s && start(s, dir, "/nonexistent-dir/bladesh_history") == 0,
		   "repl-badhist-start"))
		return;
	CHECK(expect(s, "bladesh> "), "repl-badhist-prompt");
	CHECK(line_gives(s, "version\r", "0.1.0\r\n"), "repl-badhist-works");
	s->mark = s->len;
	CHECK(send_keys(s, "\x04") && finish(s) == 0, "repl-badhist-exit-0");
	CHECK(find(s, "warning") != NULL, "repl-badhist-warning");
	free(s);
}

/* A long integration at the prompt: a progress line on the terminal,
 * Ctrl-C stops it, the samples so far are kept, the prompt comes back. */
static void interrupted_run(const char *dir, const char *hist)
{
	session *s = calloc(1, sizeof *s);
	if (!CHECK(s && start(s, dir, hist) == 0, "repl-run-start"))
		return;
	CHECK(expect(s, "bladesh> "), "repl-run-prompt");
	CHECK(line_gives(s, "reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65\r", ""),
	      "repl-run-model");
	s->mark = s->len;
	CHECK(send_keys(s, "run name=long duration=100 record=v2\r"), "repl-run-typed");
	CHECK(expect(s, "run long: t = "), "repl-run-progress-line");
	CHECK(send_now(s, "\x03"), "repl-run-ctrl-c");
	CHECK(expect(s, "interrupted at t = ") && expect(s, "samples so far are kept"), "repl-run-interrupted");
	CHECK(expect(s, "bladesh> "), "repl-run-prompt-back");
	CHECK(line_gives(s, "runs\r", "long bdf interrupted"), "repl-run-kept");
	CHECK(line_gives(s, "expr {[stat peak run=long signal=v2] > 0}\r", "1\r\n"), "repl-run-data-usable");
	s->mark = s->len;
	CHECK(send_keys(s, "\x04") && finish(s) == 0, "repl-run-exit-0");
	free(s);
}

int main(void)
{
	char dir[] = "/tmp/bladesh-repl-XXXXXX";
	if (!CHECK(mkdtemp(dir) != NULL, "repl-tempdir"))
		return tlib_done();
	if (!CHECK(access("./bladesh", X_OK) == 0, "repl-binary"))
		return tlib_done();
	char hist[sizeof dir + 16];
	snprintf(hist, sizeof hist, "%s/hist", dir);
	first_session(dir, hist);
	second_session(dir, hist);
	unwritable_history(dir);
	interrupted_run(dir, hist);
	if (unlink(hist) != 0 && errno != ENOENT)
		printf("# could not remove %s\n", hist);
	if (rmdir(dir) != 0)
		printf("# could not remove %s\n", dir);
	return tlib_done();
}
