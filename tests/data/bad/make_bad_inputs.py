#!/usr/bin/env python3
"""Writes the malformed inputs of tests/data/bad/ (run from anywhere; the step_crash_* and iges_crash_* files
are mutants of tests/data/cad_sample.* found by mutation fuzzing, docs/robustness.md, and are kept as
they are). Each NAME.EXT may have NAME.args (the CLI arguments, one per line; {FILE} is the input, {OUT}
a scratch directory, {DIR} this directory; default: export {FILE} -o {OUT}/out.ply), NAME.env (VAR=VALUE
lines) and NAME.expect (how stderr must start, where it is not 'FILE:')."""
import os, struct

here = os.path.dirname(os.path.abspath(__file__))

def w(name, data, args=None, env=None, expect=None):
    mode = 'wb' if isinstance(data, bytes) else 'w'
    with open(os.path.join(here, name), mode) as f:
        f.write(data)
    stem = os.path.splitext(name)[0]
    if args:
        open(os.path.join(here, stem + '.args'), 'w').write('\n'.join(args) + '\n')
    if env:
        open(os.path.join(here, stem + '.env'), 'w').write('\n'.join(env) + '\n')
    if expect:
        open(os.path.join(here, stem + '.expect'), 'w').write(expect + '\n')

grid = ''.join(f'v {x} {y} {(x * y) % 3}\n' for y in range(4) for x in range(4))
idx = ' '.join(str(i) for i in range(1, 17))
def nurbs(vs=grid, deg='deg 3 3', surf=f'surf 0 1 0 1 {idx}', pu='parm u 0 0 0 0 1 1 1 1', pv='parm v 0 0 0 0 1 1 1 1',
          cs='cstype bspline', end='end\n'):
    return f'{vs}{cs}\n{deg}\n{surf}\n{pu}\n{pv}\n{end}'

rgrid = ''.join(f'v {x} {y} 0 {wt}\n' for y in range(4) for x in range(4) for wt in ['1'])
def rgrid_w(weight):
    return ''.join(f'v {x} {y} 0 {weight}\n' for y in range(4) for x in range(4))

# --- OBJ free-form NURBS ---
w('nurbs_nan_point.obj', nurbs(vs=grid.replace('v 1 1 1', 'v nan 1 1')))
w('nurbs_inf_point.obj', nurbs(vs=grid.replace('v 2 1 2', 'v 2 inf 2')))
w('nurbs_zero_weight.obj', nurbs(vs=rgrid_w('0'), cs='cstype rat bspline'))
w('nurbs_negative_weight.obj', nurbs(vs=rgrid_w('-1'), cs='cstype rat bspline'))
w('nurbs_denormal_weights.obj', nurbs(vs=rgrid_w('5e-324'), cs='cstype rat bspline'))
w('nurbs_denormal_knot_span.obj', nurbs(pu='parm u 0 0 0 0 5e-324 5e-324 5e-324 5e-324', surf=f'surf 0 5e-324 0 1 {idx}'))
w('nurbs_decreasing_knots.obj', nurbs(pu='parm u 0 0 0 0 1 1 0.5 1'))
w('nurbs_degree_0.obj', nurbs(deg='deg 0 3'))
w('nurbs_degree_11.obj', nurbs(deg='deg 11 3'))
w('nurbs_wrong_knot_count.obj', nurbs(pu='parm u 0 0 0 1 1 1'))
w('nurbs_index_out_of_range.obj', nurbs(surf='surf 0 1 0 1 ' + idx.replace(' 16', ' 99')))
w('nurbs_truncated.obj', nurbs()[:-25])
w('nurbs_huge_point_1e300.obj', nurbs(vs=grid.replace('v 0 0 0', 'v 1e300 0 0')),
  args=['pick', '{FILE}', '--pixel', '10,10', '--backend', 'cpu'])
w('nurbs_newline_uv.obj', nurbs(), args=['probe', '{FILE}', '--uv', '0.5\\n0.5'], expect="--uv '0.5\\n0.5': ")
w('nurbs_uv_outside.obj', nurbs(), args=['probe', '{FILE}', '--uv', '3,0.5'])

# --- polygon meshes ---
cube_v = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n'
cube_f = 'f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n'
w('mesh_nan_vertex.obj', cube_v.replace('v 1 1 1', 'v 1 nan 1') + cube_f)
w('mesh_index_out_of_range.obj', cube_v + cube_f.replace('f 5 6 7 8', 'f 5 6 7 80'))
w('mesh_face_with_two_vertices.obj', cube_v + 'f 1 2\n')
# Every face of zero area (collinear corners): nothing to draw for any command (issue 26).
degenerate = 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 4 3\n'
w('mesh_all_degenerate.obj', degenerate)
w('mesh_all_degenerate_info.obj', degenerate, args=['info', '{FILE}'])
w('mesh_all_degenerate_render.obj', degenerate, args=['render', '{FILE}', '-o', '{OUT}/out.png'])
w('mesh_all_degenerate_probe.obj', degenerate, args=['probe', '{FILE}', '--face', '0', '--uv', '0.2,0.2'])
off_v = '0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n'
off_f = '4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n'
w('off_face_size_minus_1.off', 'OFF\n8 6 0\n' + off_v + off_f.replace('4 4 5 6 7', '-1 4 5 6 7'))
# fuzz_mesh_reader: a face colour past INT_MAX made OpenMesh allocate without bound.
w('off_face_colour_past_int_max.off', 'OFF\n8 6 0\n' + off_v + off_f.replace('4 4 5 6 7', '4 4 5 6 7 ' + '5' * 70))
w('off_vertex_past_float.off', 'OFF\n8 6 0\n' + off_v.replace('1 1 1', '1 1e300 1') + off_f)
w('off_declares_1e7_faces.off', 'OFF\n8 10000000 0\n' + off_v + off_f[:12])
w('off_declares_2e9_vertices.off', 'OFF\n2000000000 6 0\n' + off_v + off_f)
w('off_nan_vertex.off', 'OFF\n8 6 0\n' + off_v.replace('1 1 1', '1 NaN 1') + off_f)
w('off_inf_vertex.off', 'OFF\n8 6 0\n' + off_v.replace('0 1 1', '0 1 -inf') + off_f)
w('off_index_out_of_range.off', 'OFF\n8 6 0\n' + off_v + off_f.replace('4 1 2 6 5', '4 1 2 6 12'))
w('off_truncated.off', 'OFF\n8 6 0\n' + off_v + off_f[:30])
w('off_garbage.off', bytes((i * 73 + 11) % 256 for i in range(700)))
w('off_no_counts.off', 'OFF\n')
# BINARY OFF as OpenMesh reads it: little-endian int32 counts, float32 vertices, int32 face sizes and indices.
def off_binary(nv=8, nf=6, verts=None, faces=None, cut=None):
    verts = verts or [tuple(map(float, l.split())) for l in off_v.splitlines()]
    faces = faces or [tuple(map(int, l.split())) for l in off_f.splitlines()]
    b = b'OFF BINARY\n' + struct.pack('<3i', nv, nf, 0)
    b += b''.join(struct.pack('<3f', *v) for v in verts)
    b += b''.join(struct.pack(f'<{len(f)}i', *f) for f in faces)
    return b[:cut] if cut else b
cube_faces = [tuple(map(int, l.split())) for l in off_f.splitlines()]
w('off_binary_declares_2e9_faces.off', off_binary(nf=2000000000))
w('off_binary_negative_count.off', off_binary(nv=-8))
w('off_binary_face_size_minus_1.off', off_binary(faces=[(-1, 4, 5, 6, 7)] + cube_faces[1:]))
w('off_binary_index_out_of_range.off', off_binary(faces=cube_faces[:3] + [(4, 1, 2, 6, 12)] + cube_faces[4:]))
w('off_binary_nan_vertex.off', off_binary(verts=[(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1),
                                                 (1, float('nan'), 1), (0, 1, 1)]))
w('off_binary_truncated.off', off_binary(cut=150))
ply_head = 'ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n' \
           'element face 6\nproperty list uchar int vertex_indices\nend_header\n'
ply_body = off_v + off_f
w('ply_format_11e308.ply', ply_head.replace('ascii 1.0', 'ascii 11e308') + ply_body)
w('ply_property_before_element.ply', 'ply\nformat ascii 1.0\nproperty float x\n' + ply_head[len('ply\nformat ascii 1.0\n'):] + ply_body)
w('ply_2e9_elements.ply', (ply_head.replace('format ascii 1.0', 'format binary_little_endian 1.0')
                           .replace('vertex 8', 'vertex 2000000000')).encode() + bytes(200))
w('ply_unknown_type.ply', ply_head.replace('property float z', 'property quad z') + ply_body)
w('ply_no_end_header.ply', ply_head.replace('end_header\n', ''))
w('ply_truncated_binary.ply', ply_head.replace('format ascii 1.0', 'format binary_little_endian 1.0').encode() +
  struct.pack('<12f', *range(12)))
w('ply_nan_vertex.ply', ply_head + ply_body.replace('1 1 1', '1 nan 1', 1))
# fuzz_mesh_reader: OpenMesh read an index past INT_MAX as a stream error and then allocated gigabytes.
w('ply_face_index_past_int_max.ply', ply_head + off_v + off_f.replace('4 0 3 2 1', '4 0 3 2 8888888888888888888888888', 1))
w('ply_binary_face_list_2e9.ply', ply_head.replace('format ascii 1.0', 'format binary_little_endian 1.0')
  .replace('list uchar int', 'list int int').encode() + struct.pack('<24f', *range(24)) + struct.pack('<i', 2000000000) +
  bytes(100))
w('stl_garbage.stl', bytes((i * 31 + 7) % 256 for i in range(300)))
w('stl_truncated_binary.stl', b'\0' * 80 + struct.pack('<I', 12) + bytes(50 * 3))
w('stl_nan_facet.stl', b'\0' * 80 + struct.pack('<I', 1) + struct.pack('<12f', 0, 0, 1, 0, 0, 0, 1, 0, 0, float('nan'), 1, 0) + b'\0\0')
w('empty.off', b'')
os.makedirs(os.path.join(here, 'directory.obj'), exist_ok=True)
open(os.path.join(here, 'directory.obj', 'README'), 'w').write('A directory named like a surface file.\n')
w('missing_file.txt', 'The test runs export on tests/data/bad/does_not_exist.step.\n',
  args=['export', '{DIR}/does_not_exist.step', '-o', '{OUT}/out.ply'])

# --- STEP / IGES (handwritten; mutants are separate files) ---
w('step_truncated.step', open(os.path.join(here, '..', 'cad_sample.step')).read()[:20000])
w('step_garbage.step', bytes((i * 97 + 5) % 256 for i in range(2000)))
w('step_id_above_2e31.step', open(os.path.join(here, '..', 'cad_sample.step')).read().replace('#1 = ', '#3000000000 = ', 1))
w('iges_truncated.igs', open(os.path.join(here, '..', 'cad_sample.igs')).read()[:30000])
w('iges_garbage.igs', bytes((i * 13 + 1) % 256 for i in range(4000)))
step_head = ('ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((\'\'),\'2;1\');\nFILE_NAME(\'\',\'\',(\'\'),(\'\'),\'\',\'\',\'\');\n'
             'FILE_SCHEMA((\'AUTOMOTIVE_DESIGN\'));\nENDSEC;\nDATA;\n')
step_tail = 'ENDSEC;\nEND-ISO-10303-21;\n'
# OCCT's STEP reader needs memory quadratic in a long run of tokens without commas (140 KB reach 1 GiB in
# 10 s): 60 KB under a 256 MiB limit.
w('step_long_token_run.step', step_head + '#1 = CARTESIAN_POINT(\'\',(' + '1 ' * 30000 + '1));\n' + step_tail,
  env=['AB_CAD_MEMORY_MB=256'])
# ... and time quadratic in a long list of references (200 KB: 52 s): 100 KB under a 2 s limit.
w('step_long_reference_list.step', step_head + '#1 = CARTESIAN_POINT(\'\',(' + '#2,' * 25000 + '#2));\n'
  '#2 = CARTESIAN_POINT(\'\',(0.,0.,0.));\n' + step_tail, env=['AB_CAD_SECONDS=2'])

# --- scenes ---
def scene(body):
    return '{\n  "surface": "../../../examples/bicubic.obj",\n' + body + '\n}\n'
attrs = '  "attributes": [{"name": "K"}]'
w('scene_number_1e400.json', scene(attrs + ',\n  "lens": {"size": 1e400}'))
w('scene_newline_in_key.json', scene(attrs + ',\n  "lens\\n2nd line": {"size": 0.5}'))
w('scene_colour_signs.json', scene('  "attributes": [{"name": "K", "stops": [[0, "#-1-1-1"], [1, "#ffffff"]]}]'))
w('scene_unknown_key.json', scene(attrs + ',\n  "lense": {"size": 0.5}'))
w('scene_deep_nesting.json', '{"surface": "x.obj", "attributes": ' + '[' * 100000 + ']' * 100000 + '}\n')
w('scene_tolerance_denormal.json', scene(attrs + ',\n  "tessellation": {"tolerance": 5e-324, "max_triangles": 50000000}'))
w('scene_tolerance_tiny.json', scene(attrs + ',\n  "tessellation": {"tolerance": 1e-300, "max_triangles": 50000000}'))
w('scene_missing_surface.json', '{"surface": "no_such_surface.obj", "attributes": [{"name": "K"}]}\n')
w('scene_truncated.json', scene(attrs)[:40])
w('scene_binary_garbage.json', bytes((i * 151 + 3) % 256 for i in range(500)))
w('scene_unknown_attribute.json', scene('  "attributes": [{"name": "curvature\\u0007"}]'))
# An empty face list (it drew every face) and repeated face indices (3 million took 35 s and 3.6 GB).
w('scene_faces_empty.json', scene(attrs + ',\n  "faces": []'))
w('scene_faces_repeated.json', scene(attrs + ',\n  "faces": [' + ','.join(['0'] * 10000) + ']'))

# --- sample files (placed on examples/heated_plate.obj) ---
plate_samples = ['samples', '{DIR}/../../../examples/heated_plate.obj', '--samples', '{FILE}', '-o', '{OUT}/out.ply']
# OpenMesh adds a property by a linear search: 1e6 value columns took hours; more than 4096 are refused.
w('samples_4100_columns.csv', 'x,y,z,' + ','.join(f'c{i}' for i in range(4100)) + '\n0,0,0' + ',0' * 4100 + '\n',
  args=plate_samples, expect='{FILE}:')
w('samples_4100_properties.ply', 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n'
  'property float z\n' + ''.join(f'property float p{i}\n' for i in range(4100)) + 'end_header\n0 0 0' + ' 0' * 4100 + '\n',
  args=plate_samples, expect='{FILE}:')
# Values past what can be computed or drawn: refused rather than NaN results and flat ranges.
w('samples_value_1e300.csv', 'x,y,z,T\n0,0,0,1\n1,0,0,1e300\n', args=plate_samples, expect='{FILE}:')
w('scene_reference_scale_1e50.json', scene('  "attributes": [{"name": "gap", "reference": "../../../examples/bicubic.obj", '
                                           '"scale": 1e50}]'))
w('scene_idw_power_200.json', '{"surface": "../../../examples/heated_plate.obj", "attributes": [{"name": "T", '
  '"samples": "../../../examples/heated_plate_samples.csv", "power": 200}]}\n')
w('nurbs_knot_1e308.obj', nurbs(pu='parm u -1e308 -1e308 -1e308 -1e308 1e308 1e308 1e308 1e308', surf=f'surf -1e308 1e308 0 1 {idx}'))
w('probe_point_1e160.obj', nurbs(), args=['probe', '{FILE}', '--point', '1e160,0,0'], expect='--point 1e160,0,0:')
# Error lines quote at most 80 characters of the offending text (a 20 KB header line here).
w('samples_long_header.csv', 'q' * 20000 + '\n0\n', args=plate_samples, expect='{FILE}:')
# --grid 100000,100000 (the documented maximum) is 1e10 rows: refused before the first, not terabytes later.
w('export_grid_1e10_rows.obj', nurbs(), args=['export', '{FILE}', '--grid', '100000,100000', '-o', '{OUT}/out.csv'],
  expect='{OUT}/out.csv:')
