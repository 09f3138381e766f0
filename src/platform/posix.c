/* The platform layer on POSIX.1-2008 systems (platform.h); on Linux it
 * also uses O_TMPFILE (open(2)), behind #ifdef, with the POSIX way kept. */
#if defined(__linux__)
#define _GNU_SOURCE /* O_TMPFILE, AT_EMPTY_PATH */
#endif
#define _POSIX_C_SOURCE 200809L

#include "platform/platform.h"

#if defined(__GLIBC__)
#include <malloc.h> /* mallopt */
#endif
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h> /* uintptr_t */
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h> /* TIOCGWINSZ: not POSIX, but on every system with terminals */
#include <sys/mman.h> /* madvise */
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include "platform/temp_name.h"
#include "raylab/options.h"

const char *platform_name(void) { return "posix"; }

/* A sanitizer's allocator does not take its memory from the heap: the
 * probe would only cost it a 64 MiB block to poison and keep. */
#if defined(__SANITIZE_ADDRESS__)
#define RAYLAB_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define RAYLAB_SANITIZED_ALLOCATOR 1
#endif
#endif

#if defined(__GLIBC__) && defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(RAYLAB_SANITIZED_ALLOCATOR)
#define RAYLAB_ADVISE_HUGE_HEAP 1
/* The heap's first HEAP_HUGE_RESERVE bytes are reserved at once (one
 * block of that size, freed) and advised for transparent huge pages
 * (docs/portability.md, "The allocator"): one fault then maps 2 MiB, not
 * 4 KiB. The reservation is address space only; a page is still mapped
 * when first touched. No page of the advised range may be touched before
 * the advice (the kernel maps a huge page only where no small one is), so
 * it ends below the header malloc writes after the block. The heap's
 * start below its first 2 MiB boundary is taken by one block that is
 * never touched, so that the scene's memory begins on the boundary. */
enum { HEAP_HUGE_RESERVE = 64 << 20, HUGE_PAGE_BYTES = 2 << 20 };

static uintptr_t round_to_huge_page(uintptr_t address, int up)
{
    uintptr_t mask = (uintptr_t)HUGE_PAGE_BYTES - 1;
    return up ? (address + mask) & ~mask : address & ~mask;
}

/* The untouched block below the boundary, kept for the process's life
 * (a static, so that leak checkers see it reachable). */
static void *heap_head;

static void advise_huge_heap(void)
{
    uintptr_t before = (uintptr_t)sbrk(0), top, begin, end;
    void *volatile probe; /* volatile: the pair below must not be optimised away */
    if (sizeof(void *) < 8 || before == (uintptr_t)-1)
        return; /* a 32-bit address space is too small to reserve in */
    probe = malloc(HEAP_HUGE_RESERVE);
    if (probe == NULL)
        return;
    top = (uintptr_t)probe; /* taken before the free, after which the pointer is indeterminate */
    free(probe);
    end = (uintptr_t)sbrk(0);
    if (end == (uintptr_t)-1 || end <= before || top > end || end - top < HEAP_HUGE_RESERVE)
        return; /* malloc did not take the block from this heap (valgrind's allocator, a mapping) */
    begin = round_to_huge_page(top, 1);
    end = round_to_huge_page(top + HEAP_HUGE_RESERVE, 0); /* below the header after the block */
    if (end <= begin || madvise((void *)begin, end - begin, MADV_HUGEPAGE) != 0)
        return; /* a hint: without it, only speed is lost */
    if (begin > top)
        heap_head = malloc(begin - top);
}
#endif

void platform_tune_memory(void)
{
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
    /* Blocks of up to 1 GiB from the heap rather than from their own
     * mappings (which free unmaps), and the heap not trimmed below 1 GiB
     * of free space: a render keeps its peak memory until it ends. */
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
#if defined(RAYLAB_ADVISE_HUGE_HEAP)
    advise_huge_heap();
#endif
}

double platform_seconds(void)
{
    struct timespec now;
    if (clock_gettime(CLOCK_MONOTONIC, &now) != 0)
        return (double)time(NULL);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

/* clock() would wrap after 72 minutes where clock_t is a 32-bit long. */
double platform_cpu_seconds(void)
{
    struct timespec used;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &used) != 0)
        return (double)clock() / CLOCKS_PER_SEC;
    return (double)used.tv_sec + 1e-9 * (double)used.tv_nsec;
}

int platform_stderr_is_terminal(void) { return isatty(STDERR_FILENO); }

static int columns_from_environment(void)
{
    const char *text = getenv("COLUMNS");
    long columns = text ? strtol(text, NULL, 10) : 0;
    return columns > 0 && columns < 100000 ? (int)columns : 80;
}

int platform_stderr_columns(void)
{
#ifdef TIOCGWINSZ
    struct winsize size;
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
        return size.ws_col;
#endif
    return columns_from_environment();
}

int platform_path_exists(const char *path) { return access(path, F_OK) == 0 || errno != ENOENT; }

int platform_is_directory(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 && S_ISDIR(info.st_mode);
}

int platform_regular_file_size(FILE *file, unsigned long long *size)
{
    struct stat info;
    if (fstat(fileno(file), &info) != 0)
        return -1;
    if (!S_ISREG(info.st_mode))
        return 1;
    *size = (unsigned long long)info.st_size;
    return 0;
}

/* ---- what a path names ---- */

static platform_file_kind kind_of_mode(mode_t mode)
{
    if (S_ISREG(mode))
        return PLATFORM_FILE_REGULAR;
    if (S_ISDIR(mode))
        return PLATFORM_FILE_DIRECTORY;
    if (S_ISCHR(mode))
        return PLATFORM_FILE_CHARACTER_DEVICE;
    if (S_ISFIFO(mode))
        return PLATFORM_FILE_FIFO;
    if (S_ISSOCK(mode))
        return PLATFORM_FILE_SOCKET;
    if (S_ISBLK(mode))
        return PLATFORM_FILE_BLOCK_DEVICE;
    return PLATFORM_FILE_OTHER;
}

int platform_file_kind_of(const char *path, platform_file_kind *kind)
{
    struct stat info;
    if (stat(path, &info) == 0) {
        *kind = kind_of_mode(info.st_mode);
        return 0;
    }
    if (errno != ENOENT)
        return -1;
    /* Nothing there, or a link to nothing: either way a new file. A
     * missing folder on the way is found when the file is created. */
    *kind = PLATFORM_FILE_NONE;
    return 0;
}

/* A link's text, resolved against the folder of the link itself. */
static char *link_destination(const char *link)
{
    char buffer[4096];
    const char *slash;
    size_t folder;
    ssize_t length = readlink(link, buffer, sizeof buffer - 1);
    char *joined;
    if (length < 0)
        return NULL;
    if ((size_t)length >= sizeof buffer - 1) {
        errno = ENAMETOOLONG;
        return NULL;
    }
    buffer[length] = '\0';
    slash = strrchr(link, '/');
    folder = buffer[0] == '/' || !slash ? 0 : (size_t)(slash - link) + 1;
    joined = malloc(folder + (size_t)length + 1);
    if (!joined) {
        errno = ENOMEM;
        return NULL;
    }
    memcpy(joined, link, folder);
    memcpy(joined + folder, buffer, (size_t)length + 1);
    return joined;
}

char *platform_follow_links(const char *path)
{
    char *current = malloc(strlen(path) + 1);
    struct stat info;
    int hops;
    if (!current) {
        errno = ENOMEM;
        return NULL;
    }
    strcpy(current, path);
    for (hops = 0; hops <= 40; hops++) {
        char *next;
        if (lstat(current, &info) != 0 || !S_ISLNK(info.st_mode))
            return current; /* not a link (or nothing: a new file) */
        next = link_destination(current);
        free(current);
        if (!next)
            return NULL;
        current = next;
    }
    free(current);
    errno = ELOOP;
    return NULL;
}

static int same_identity(const struct stat *a, const struct stat *b)
{
    return a->st_dev == b->st_dev && a->st_ino == b->st_ino;
}

int platform_same_file(const char *a, const char *b)
{
    struct stat first, second;
    return stat(a, &first) == 0 && stat(b, &second) == 0 && same_identity(&first, &second);
}

int platform_same_file_as_stdin(const char *path)
{
    struct stat input, file;
    return fstat(STDIN_FILENO, &input) == 0 && stat(path, &file) == 0 && same_identity(&input, &file);
}

/* The folder part of path ("." when it has none), malloc'd. */
static char *folder_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    size_t length = slash ? (size_t)(slash - path) : 1;
    char *folder;
    if (slash == path)
        length = 1; /* "/x": the root */
    folder = malloc(length + 1);
    if (!folder) {
        errno = ENOMEM;
        return NULL;
    }
    memcpy(folder, slash ? path : ".", length);
    folder[length] = '\0';
    return folder;
}

int platform_check_writable(const char *path)
{
    char *folder = folder_of(path);
    struct stat info;
    int status;
    if (!folder)
        return -1;
    status = access(folder, W_OK | X_OK);
    if (status == 0 && (stat(folder, &info) != 0 || !S_ISDIR(info.st_mode))) {
        errno = ENOTDIR;
        status = -1;
    }
    free(folder);
    return status;
}

static int connect_socket(const char *path)
{
    struct sockaddr_un address;
    int fd, saved;
    if (strlen(path) >= sizeof address.sun_path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memset(&address, 0, sizeof address);
    address.sun_family = AF_UNIX;
    strcpy(address.sun_path, path);
    fd = socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0)
        return -1;
    if (connect(fd, (const struct sockaddr *)&address, sizeof address) != 0) {
        saved = errno;
        close(fd);
        errno = saved;
        return -1;
    }
    return fd;
}

FILE *platform_open_stream(const char *path)
{
    struct stat info;
    FILE *file;
    int fd, saved;
    if (stat(path, &info) != 0)
        return NULL;
    if (S_ISSOCK(info.st_mode))
        fd = connect_socket(path);
    else
        fd = open(path, O_WRONLY | O_NOCTTY);
    if (fd < 0)
        return NULL;
    file = fdopen(fd, "wb");
    if (!file) {
        saved = errno;
        close(fd);
        errno = saved;
    }
    return file;
}

/* ---- temporary files that become the output ----
 * Every live temporary file of this process is in a list, so that the
 * debris sweep never opens one: closing any descriptor of a file drops
 * this process's locks on it (POSIX record locks). */
struct platform_temp {
    FILE *file;
    char *target; /* where it goes */
    char *name;   /* its name; "" while it has none (O_TMPFILE) */
    char *link_name; /* O_TMPFILE: the name it is linked in under, made early */
    dev_t device;
    ino_t inode;
    platform_temp *next_live;
};

static platform_temp *live_temps;

static void live_add(platform_temp *temp)
{
    temp->next_live = live_temps;
    live_temps = temp;
}

static void live_remove(platform_temp *temp)
{
    platform_temp **p;
    for (p = &live_temps; *p; p = &(*p)->next_live)
        if (*p == temp) {
            *p = temp->next_live;
            return;
        }
}

static int is_live(const struct stat *info)
{
    const platform_temp *t;
    for (t = live_temps; t; t = t->next_live)
        if (t->device == info->st_dev && t->inode == info->st_ino)
            return 1;
    return 0;
}

/* The named temporary file to remove if a second signal comes (copied:
 * the handler may read only what is already in place). */
static volatile sig_atomic_t interrupt_count;
static volatile sig_atomic_t interrupt_temp_ready;
static char interrupt_temp_path[4096];

static void set_interrupt_temp(const char *path)
{
    /* A path too long to copy is not removed by a second signal; the next
     * run on the same output removes it. */
    interrupt_temp_ready = 0;
    if (path && strlen(path) < sizeof interrupt_temp_path) {
        memcpy(interrupt_temp_path, path, strlen(path) + 1);
        interrupt_temp_ready = 1;
    }
}

static int lock_whole_file(int fd)
{
    struct flock lock;
    memset(&lock, 0, sizeof lock);
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    return fcntl(fd, F_SETLK, &lock);
}

/* The longest file name the target's folder takes (255 where it cannot
 * say). */
static size_t name_limit(const char *target)
{
    char *folder = folder_of(target);
    long limit = folder ? pathconf(folder, _PC_NAME_MAX) : -1;
    free(folder);
    return limit > 16 ? (size_t)limit : 255;
}

/* ".<name>.raylab-" and where the name part starts in the full path. */
static char *temp_prefix(const char *target)
{
    return temp_name_template(target, "", name_limit(target), TEMP_NAME_SUFFIX_LENGTH);
}

/* Removes what a killed run left beside target: a regular file named
 * prefix + six letters or digits that no process holds locked. */
static void sweep_debris(const char *target)
{
    char *prefix = temp_prefix(target), *folder = folder_of(target);
    const char *slash, *base;
    size_t base_length, folder_length;
    struct dirent *entry;
    DIR *dir;
    if (!prefix || !folder || !(dir = opendir(folder))) {
        free(prefix);
        free(folder);
        return;
    }
    slash = strrchr(prefix, '/');
    base = slash ? slash + 1 : prefix;
    base_length = strlen(base);
    folder_length = slash ? (size_t)(slash - prefix) + 1 : 0;
    while ((entry = readdir(dir)) != NULL) {
        char path[4096 + 256];
        struct stat before, after;
        int fd;
        if (strncmp(entry->d_name, base, base_length) != 0 ||
            !temp_name_is_suffix(entry->d_name + base_length) ||
            folder_length + strlen(entry->d_name) >= sizeof path)
            continue;
        memcpy(path, prefix, folder_length);
        strcpy(path + folder_length, entry->d_name);
        if (lstat(path, &before) != 0 || !S_ISREG(before.st_mode) || is_live(&before))
            continue;
        fd = open(path, O_RDWR | O_NOFOLLOW | O_NONBLOCK);
        if (fd < 0)
            continue;
        /* Locked: its process is alive and writing it. */
        if (fstat(fd, &after) == 0 && same_identity(&before, &after) && lock_whole_file(fd) == 0)
            unlink(path);
        close(fd);
    }
    closedir(dir);
    free(prefix);
    free(folder);
}

static unsigned long suffix_seed(unsigned attempt)
{
    struct timespec now;
    unsigned long seed = (unsigned long)getpid() * 2654435761UL + attempt * 40503UL;
    if (clock_gettime(CLOCK_REALTIME, &now) == 0)
        seed ^= (unsigned long)now.tv_nsec * 2246822519UL ^ (unsigned long)now.tv_sec;
    return seed;
}

/* A name "<prefix>XXXXXX" that nothing has yet (malloc'd). */
static char *fresh_name(const char *target, unsigned attempt)
{
    char suffix[TEMP_NAME_SUFFIX_LENGTH + 1];
    temp_name_make_suffix(suffix_seed(attempt), suffix);
    return temp_name_template(target, suffix, name_limit(target), TEMP_NAME_SUFFIX_LENGTH);
}

static int remember_identity(platform_temp *temp, int fd)
{
    struct stat info;
    if (fstat(fd, &info) != 0)
        return -1;
    temp->device = info.st_dev;
    temp->inode = info.st_ino;
    /* A sweep by another run removed it between creation and lock. */
    if (info.st_nlink == 0 && temp->name[0]) {
        errno = EAGAIN;
        return -1;
    }
    return 0;
}

/* mkstemp's way: an exclusive create under a fresh name, then the lock. */
static int create_named(platform_temp *temp)
{
    mode_t mask;
    unsigned attempt;
    int fd, saved;
    for (attempt = 0; attempt < 100; attempt++) {
        free(temp->name);
        temp->name = fresh_name(temp->target, attempt);
        if (!temp->name) {
            errno = ENOMEM;
            return -1;
        }
        fd = open(temp->name, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW, 0600);
        if (fd < 0) {
            if (errno == EEXIST)
                continue;
            return -1;
        }
        /* Unlockable (a file system without locks): then no sweep removes
         * it either, since theirs fails the same way. */
        if ((lock_whole_file(fd) != 0 && errno != ENOLCK && errno != EOPNOTSUPP) ||
            remember_identity(temp, fd) != 0) {
            saved = errno;
            close(fd);
            if (saved != EAGAIN)
                unlink(temp->name);
            continue;
        }
        /* Created private (0600); give it the usual mode now. */
        mask = umask(0);
        umask(mask);
        (void)fchmod(fd, (mode_t)(0666 & ~mask)); /* failing only narrows who may read it */
        return fd;
    }
    errno = EEXIST;
    return -1;
}

#ifdef O_TMPFILE
/* An unnamed file in the target's folder, when the file system has them
 * and it can be linked in at the end. */
static int create_unnamed(platform_temp *temp)
{
    char *folder = folder_of(temp->target), proc[64];
    int fd;
    temp->link_name = fresh_name(temp->target, 0);
    if (!folder || !temp->link_name) {
        free(folder);
        return -1;
    }
    fd = open(folder, O_TMPFILE | O_RDWR, 0666);
    free(folder);
    if (fd < 0)
        return -1;
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
    if (access(proc, F_OK) != 0 || remember_identity(temp, fd) != 0) {
        close(fd);
        return -1;
    }
    (void)lock_whole_file(fd);
    return fd;
}

/* Gives the unnamed file a fresh hidden name beside its target, in the
 * buffer made when it was created (so that nothing fails for memory after
 * the render). */
static int link_unnamed(platform_temp *temp)
{
    char proc[64], suffix[TEMP_NAME_SUFFIX_LENGTH + 1];
    size_t length = strlen(temp->link_name);
    unsigned attempt;
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fileno(temp->file));
    for (attempt = 0; attempt < 100; attempt++) {
        temp_name_make_suffix(suffix_seed(attempt), suffix);
        memcpy(temp->link_name + length - TEMP_NAME_SUFFIX_LENGTH, suffix, TEMP_NAME_SUFFIX_LENGTH);
        if (linkat(AT_FDCWD, proc, AT_FDCWD, temp->link_name, AT_SYMLINK_FOLLOW) == 0) {
            free(temp->name);
            temp->name = temp->link_name;
            temp->link_name = NULL;
            set_interrupt_temp(temp->name);
            return 0;
        }
        if (errno != EEXIST)
            return -1;
    }
    errno = EEXIST;
    return -1;
}
#endif

static void temp_free(platform_temp *temp)
{
    live_remove(temp);
    if (temp->file)
        fclose(temp->file);
    free(temp->target);
    free(temp->name);
    free(temp->link_name);
    free(temp);
}

platform_temp *platform_temp_create(const char *target)
{
    platform_temp *temp = calloc(1, sizeof *temp);
    const char *named = getenv("RAYLAB_NAMED_TEMP");
    int fd = -1, saved;
    if (!temp || !(temp->target = malloc(strlen(target) + 1)) || !(temp->name = calloc(1, 1))) {
        if (temp)
            free(temp->target);
        free(temp);
        errno = ENOMEM;
        return NULL;
    }
    strcpy(temp->target, target);
    sweep_debris(target);
#ifdef O_TMPFILE
    if (!named || !named[0])
        fd = create_unnamed(temp);
#else
    (void)named;
#endif
    if (fd < 0)
        fd = create_named(temp);
    if (fd < 0 || !(temp->file = fdopen(fd, "w+b"))) {
        saved = errno;
        if (fd >= 0)
            close(fd);
        if (temp->name[0])
            unlink(temp->name);
        temp_free(temp);
        errno = saved;
        return NULL;
    }
    live_add(temp);
    if (temp->name[0])
        set_interrupt_temp(temp->name);
    return temp;
}

FILE *platform_temp_file(platform_temp *temp) { return temp->file; }

const char *platform_temp_name(const platform_temp *temp) { return temp->name; }

int platform_temp_publish(platform_temp *temp)
{
    int saved;
    if (platform_sync_file(temp->file) != 0)
        goto failed;
#ifdef O_TMPFILE
    if (!temp->name[0] && link_unnamed(temp) != 0)
        goto failed;
#endif
    if (rename(temp->name, temp->target) != 0)
        goto failed;
    set_interrupt_temp(NULL);
    temp->name[0] = '\0';
    /* The lock goes with the descriptor, after the rename. */
    if (fclose(temp->file) != 0) {
        temp->file = NULL;
        saved = errno;
        temp_free(temp);
        errno = saved;
        return -1;
    }
    temp->file = NULL;
    temp_free(temp);
    return 0;
failed:
    saved = errno;
    platform_temp_discard(temp);
    errno = saved;
    return -1;
}

void platform_temp_discard(platform_temp *temp)
{
    if (!temp)
        return;
    if (temp->name[0]) {
        set_interrupt_temp(NULL);
        unlink(temp->name);
    }
    temp_free(temp);
}

int platform_sync_file(FILE *file)
{
    if (fflush(file) != 0)
        return -1;
    return fsync(fileno(file));
}

/* ---- stopping ---- only async-signal-safe calls in the handler. */
static volatile sig_atomic_t interrupt_first = SIGINT;
static volatile sig_atomic_t interrupt_notice = 1;

static const char *signal_name(int signal_number)
{
    return signal_number == SIGTERM ? "SIGTERM" : signal_number == SIGHUP ? "SIGHUP" : "SIGINT";
}

static int signal_status(int signal_number)
{
    return signal_number == SIGTERM   ? EXIT_RAYLAB_TERMINATED
           : signal_number == SIGHUP ? EXIT_RAYLAB_HANGUP
                                     : EXIT_RAYLAB_INTERRUPTED;
}

static void write_text(const char *text) { (void)!write(STDERR_FILENO, text, strlen(text)); }

static void on_interrupt(int signal_number)
{
    int saved = errno;
    if (interrupt_count == 0)
        interrupt_first = signal_number;
    interrupt_count++;
    if (interrupt_count >= 2) {
        if (interrupt_temp_ready)
            unlink(interrupt_temp_path);
        if (interrupt_notice == 2) /* end the progress line */
            write_text("\n");
        _exit(signal_status(interrupt_first));
    }
    if (interrupt_notice) {
        write_text(interrupt_notice == 2 ? "\nraylab: " : "raylab: ");
        write_text(signal_name(signal_number));
        write_text(": stopping after this row (a second signal stops at once)\n");
    }
    errno = saved;
}

void platform_interrupt_install(void)
{
    static const int stops[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction action;
    size_t i;
    memset(&action, 0, sizeof action);
    action.sa_handler = on_interrupt;
    /* A write to a pipe or a wait for a FIFO's reader goes on after the
     * first signal (only the row loop stops); the second exits anyway. */
    action.sa_flags = SA_RESTART;
    sigemptyset(&action.sa_mask);
    for (i = 0; i < sizeof stops / sizeof stops[0]; i++)
        sigaddset(&action.sa_mask, stops[i]);
    for (i = 0; i < sizeof stops / sizeof stops[0]; i++)
        sigaction(stops[i], &action, NULL);
}

int platform_interrupt_count(void) { return (int)interrupt_count; }

int platform_interrupt_status(void) { return signal_status(interrupt_first); }

const char *platform_interrupt_name(void) { return signal_name(interrupt_first); }

void platform_interrupt_set_notice(int mode) { interrupt_notice = mode; }

int platform_raise(platform_signal which)
{
    static const int numbers[] = {SIGINT, SIGTERM, SIGHUP, SIGKILL};
    return raise(numbers[which]);
}
