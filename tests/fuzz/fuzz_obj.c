/* fuzz_obj.c: libFuzzer target for the OBJ reader (rs_obj_parse): v, vn and f
 * lines, negative indices, fan triangulation, numbers out of range.
 * Issue 19: a malformed mesh gets "FILE:LINE: message", never a crash or UB. */
#include "fuzz_util.h"

#include "../../src/obj.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rs_obj_mesh mesh;
    memset(&mesh, 0, sizeof mesh);
    rs_error err = {0};
    /* The reader takes a length: the input as it is, NULs and all. */
    const bool ok = rs_obj_parse((const char *)data, size, "fuzz.obj", &mesh, &err);
    if (!ok && (err.status == 0 || err.msg[0] == '\0')) abort();
    if (ok) {
        /* Every face index resolved into range (obj.h). */
        for (int f = 0; f < mesh.n_faces; f++)
            for (int i = 0; i < 3; i++) {
                if (mesh.faces[f][i] < 0 || mesh.faces[f][i] >= mesh.n_vertices) abort();
                if (mesh.face_normals != NULL && mesh.face_normals[f][i] >= mesh.n_normals) abort();
            }
    }
    rs_obj_free(&mesh);
    return 0;
}
