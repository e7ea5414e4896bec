
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
static {{ cpptype }}* _sk_ptr_{{ name }} = 0;
static long _sk_len_{{ name }} = 0;
static inline {{ cpptype }}* _sk_map_{{ name }}() {
    if (!_sk_ptr_{{ name }}) {
        const char* path = getenv("{{ env }}");
        int fd = path ? open(path, O_RDWR) : -1;
        struct stat st;
        if (fd < 0 || fstat(fd, &st) != 0) { fprintf(stderr, "spore-kit: cannot open buffer {{ env }}\n"); exit(3); }
        _sk_len_{{ name }} = st.st_size / sizeof({{ cpptype }});
        _sk_ptr_{{ name }} = ({{ cpptype }}*) mmap(0, st.st_size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
        close(fd);
    }
    return _sk_ptr_{{ name }};
}
