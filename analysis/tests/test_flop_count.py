"""flop_count.py on a hand-made callgrind profile and objdump text."""
import json

import pytest

import flop_count as fc

OBJDUMP = """
/tmp/prog:     file format elf64-x86-64


Disassembly of section .text:

0000000000001000 <kernel>:
    1000:\tmovsd  (%rdi),%xmm0
    1004:\taddsd  %xmm1,%xmm0
    1008:\tmulpd  %xmm2,%xmm3
    100c:\tvfmadd231pd %ymm1,%ymm2,%ymm0
    1011:\tvfmadd213sd (%rax),%xmm1,%xmm2
    1016:\tsqrtsd %xmm0,%xmm0
    101a:\tdivss  %xmm1,%xmm2
    101e:\tvmulps %ymm1,%ymm2,%ymm3
    1022:\tucomisd %xmm1,%xmm0
    1026:\tcvtsi2sd %rax,%xmm4
    102b:\tandpd  %xmm5,%xmm0
    102f:\tminsd  %xmm1,%xmm0
    1033:\tcall   2000 <helper>
    1038:\tlock addq $0x1,(%rdx)
    103d:\tret

0000000000002000 <helper>:
    2000:\tfmull  (%rsp)
    2003:\tunpcklpd %xmm1,%xmm0
    2007:\tpxor   %xmm0,%xmm0
    200b:\tmovsl  %ds:(%rsi),%es:(%rdi)
    200c:\tvcmpltpd %ymm1,%ymm2,%ymm3
    2011:\tret
"""

# kernel runs each instruction 10 times except the FMA pair (100 times), helper's 7 times;
# the call's inclusive cost (42) is not a self cost.
CALLGRIND = """# callgrind format
version: 1
positions: instr line
events: Ir

ob=(1) /tmp/prog
fl=(1) kernel.rs
fn=(1) kernel
0x1000 10 10
+4 * 10
+4 +1 10
fi=(2) inlined.rs
+4 3 100
+5 * 100
fe=(1)
+5 12 10
+4 * 10
+4 * 10
+4 * 10
+4 * 10
+5 * 10
+4 * 10
cfn=(2) helper
calls=10 0x2000 20
+4 * 42
* * 10
+5 * 10
+5 * 10

fn=(2)
0x2000 20 7
+3 * 7
+4 * 7
+4 * 7
+1 * 7
+5 * 7
ob=(2) /lib/other.so
fn=(3) elsewhere
0x500 0 5
totals: 377
"""


# mnemonic, operands, field of the classification, expected value
CLASSIFIED = [
    ("vfnmadd132ps", "%xmm1,%xmm2,%xmm0", "flops", 8),
    ("vfmadd213sd", "(%rax),%xmm1,%xmm2", "flops", 2),
    ("addpd", "%xmm1,%xmm0", "flops", 2),
    ("vaddpd", "%zmm1,%zmm2,%zmm0", "lanes", 8),
    ("vsqrtsd", "%xmm0,%xmm1,%xmm1", "op", "sqrt"),
    ("maxss", "%xmm1,%xmm0", "precision", "f32"),
    ("faddp", "%st,%st(1)", "precision", "x87"),
    ("vpminsd", "%xmm1,%xmm2,%xmm0", "class", "simd_integer"),
    ("movsd", "%xmm1,%xmm0", "class", "fp_move"),
    ("movsl", "%ds:(%rsi),%es:(%rdi)", "class", "other"),
    ("vcvttsd2si", "%xmm0,%rax", "class", "fp_convert"),
    ("cmpnlesd", "%xmm1,%xmm0", "class", "fp_compare"),
    ("vxorpd", "%xmm0,%xmm0,%xmm0", "class", "fp_logic"),
    ("vbroadcastsd", "%xmm0,%ymm0", "class", "fp_shuffle"),
    ("roundsd", "$0x9,%xmm0,%xmm0", "class", "fp_round"),
    ("fldl", "(%rsp)", "class", "x87_other"),
    ("imul", "%rax,%rdx", "class", "other"),
]


def test_classify():
    assert fc.classify("vfmadd231pd", "%ymm1,%ymm2,%ymm0") == {
        "class": "fp_arith", "op": "fma", "precision": "f64", "lanes": 4, "flops": 8}
    for mnemonic, operands, field, expected in CLASSIFIED:
        assert fc.classify(mnemonic, operands)[field] == expected, (mnemonic, operands, field)


def test_parse_objdump_drops_prefixes_and_comments():
    d = fc.parse_objdump(OBJDUMP.splitlines())
    assert d[0x1038] == ("addq", "$0x1,(%rdx)")
    assert d[0x1033] == ("call", "2000 <helper>")
    assert d[0x103d] == ("ret", "")
    assert set(fc.parse_objdump(OBJDUMP.splitlines(), {0x1000, 0x9999})) == {0x1000}


def test_parse_callgrind_resolves_compression_and_skips_call_costs():
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    k = p["costs"][("/tmp/prog", "kernel")]
    assert k[0x100c] == 100 and k[0x1011] == 100
    assert k[0x1033] == 10  # the self cost of the call, not its inclusive 42
    assert sorted(k) == [0x1000, 0x1004, 0x1008, 0x100c, 0x1011, 0x1016, 0x101a, 0x101e,
                         0x1022, 0x1026, 0x102b, 0x102f, 0x1033, 0x1038, 0x103d]
    assert sorted(p["costs"][("/tmp/prog", "helper")]) == [0x2000, 0x2003, 0x2007, 0x200b,
                                                            0x200c, 0x2011]
    assert p["costs"][("/lib/other.so", "elsewhere")] == {0x500: 5}
    assert p["total"] == p["totals"] == 377


def test_parse_callgrind_needs_instruction_positions():
    with pytest.raises(ValueError):
        fc.parse_callgrind(["events: Ir", "fn=f", "10 5"])


def test_count_weights_and_classes():
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    out = fc.count(p["costs"], {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())})
    # kernel: addsd 10, mulpd 2*10, fma ymm 8*100, fma sd 2*100, sqrtsd 10, minsd 10 (f64);
    # divss 10, vmulps ymm 8*10 (f32); helper: fmull 7 (x87)
    assert out["flops_by_precision"] == {"f64": 10 + 20 + 800 + 200 + 10 + 10, "f32": 90, "x87": 7}
    assert out["flops"] == 1050 + 90 + 7
    assert out["flops_by_width"] == {"f64x1": 230, "f64x2": 20, "f64x4": 800, "f32x1": 10,
                                     "f32x8": 80, "x87x1": 7}
    assert out["flops_by_op"]["f64 fma"] == 1000
    assert out["instructions"] == 377
    assert out["not_disassembled"] == 5 and out["not_found"] == 0
    cl = out["instructions_by_class"]
    assert cl["fp_arith"] == 10 + 10 + 100 + 100 + 10 + 10 + 10 + 10 + 7
    assert cl["fp_move"] == 10 and cl["fp_compare"] == 10 + 7 and cl["fp_convert"] == 10
    assert cl["fp_logic"] == 10 and cl["fp_shuffle"] == 7 and cl["simd_integer"] == 7
    assert cl["other"] == 10 + 10 + 10 + 7 + 7
    assert out["top_functions"][0]["function"] == "kernel"
    assert out["top_functions"][1] == {"function": "helper", "object": "prog", "flops": 7,
                                       "fp_arith_instructions": 7, "instructions": 42}
    assert abs(out["fp_arith_share"] - cl["fp_arith"] / 377) < 1e-15
    json.dumps(out)


def test_per_step_is_the_difference_over_the_particle_steps():
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    one = fc.count(p["costs"], {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())})
    # the "long" run: the same set-up plus the kernel's costs again, 10 more steps of 3 + 1
    # particles
    p2 = fc.parse_callgrind(CALLGRIND.splitlines())
    k1, k2 = p["costs"][("/tmp/prog", "kernel")], p2["costs"][("/tmp/prog", "kernel")]
    for a in k2:
        k2[a] += k1[a]
    two = fc.count(p2["costs"], {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())})
    run = {"case": "c", "particles": 3, "wall_particles": 1, "t_end": 1.0, "threads": 1,
           "neighbour_list_builds": 1}
    one["run"], two["run"] = dict(run, steps=5), dict(run, steps=15)
    r = fc.per_step(one, two)
    kernel_flops, kernel_instr = 1140, 330
    assert r["fluid_particle_steps"] == 30 and r["fluid_and_wall_particle_steps"] == 40
    assert r["per_fluid_particle_step"]["flops"] == pytest.approx(kernel_flops / 30)
    assert r["per_fluid_particle_step"]["instructions"] == pytest.approx(kernel_instr / 30)
    assert r["per_fluid_and_wall_particle_step"]["flops"] == pytest.approx(kernel_flops / 40)
    assert r["per_fluid_particle_step"]["flops_by_precision"]["x87"] == 0
    assert r["top_functions"][0]["function"] == "kernel"
    assert r["top_functions"][0]["share_of_flops"] == pytest.approx(1.0)
    with pytest.raises(ValueError):
        fc.per_step(two, one)


ADDR2LINE = """0x0000000000001004
<I as core::iter::traits::collect::IntoIterator>::into_iter
/rustc/0123abcd/library/core/src/iter/traits/collect.rs:323
thermosph::scheme::rates::pair
/home/u/thermosph/src/scheme/rates.rs:88 (discriminator 2)
<rayon::iter::for_each::ForEachConsumer<F> as rayon::iter::plumbing::Folder<T>>::consume_iter
/home/u/.cargo/registry/src/index.crates.io-1949cf8c6b5b557f/rayon-1.12.0/src/iter/for_each.rs:55
0x0000000000001008
core::f64::<impl f64>::sqrt
/rustc/0123abcd/library/std/src/f64.rs:10
0x000000000000100c
??
??:0
"""


def test_source_attribution_takes_the_innermost_frame_of_the_program():
    fr = fc.parse_addr2line(ADDR2LINE.splitlines(), [0x1004, 0x1008, 0x100c])
    assert len(fr[0x1004]) == 3 and fr[0x1004][1] == (
        "thermosph::scheme::rates::pair", "/home/u/thermosph/src/scheme/rates.rs", "88")
    assert fc.own_frame(fr[0x1004])[0] == "thermosph::scheme::rates::pair"
    assert fc.own_frame(fr[0x1008])[0] == "core::f64::<impl f64>::sqrt"  # only library frames
    assert fc.own_frame(fr[0x100c]) == ("??", "??", "0")
    assert fc.own_frame([]) is None
    assert fc.short_path("/home/u/thermosph/src/scheme/rates.rs", "/home/u/thermosph") == "src/scheme/rates.rs"
    assert fc.short_path("/rustc/0123abcd/library/std/src/f64.rs", "/x") == "rust:library/std/src/f64.rs"
    assert fc.short_path(fr[0x1004][2][1], "/x") == "rayon-1.12.0/src/iter/for_each.rs"


def test_count_puts_flops_to_source_functions():
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    frames = {("/tmp/prog", 0x100c): ("pair", "src/rates.rs", "88"),
              ("/tmp/prog", 0x1011): ("pair", "src/rates.rs", "89")}
    out = fc.count(p["costs"], {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())}, frames)
    top = out["top_source_functions"]
    assert top[0] == {"function": "pair", "file": "src/rates.rs", "flops": 1000,
                      "fp_arith_instructions": 200}
    assert top[1]["function"] == "kernel" and top[1]["flops"] == 140  # the rest, unattributed
    assert out["top_source_lines"][0] == {"line": "src/rates.rs:88", "flops": 800}


def test_per_step_lists_the_mnemonics():
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    dis = {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())}
    one, two = fc.count(p["costs"], dis), fc.count(p["costs"], dis)
    two["mnemonics"]["fp_arith vfmadd231pd"]["instructions"] += 60
    two["mnemonics"]["fp_arith vfmadd231pd"]["flops"] += 480
    run = {"case": "c", "particles": 3, "wall_particles": 1, "t_end": 1.0, "threads": 1,
           "neighbour_list_builds": 1}
    one["run"], two["run"] = dict(run, steps=5), dict(run, steps=15)
    m = fc.per_step(one, two)["mnemonics_per_fluid_particle_step"]
    assert next(iter(m)) == "fp_arith vfmadd231pd"
    assert m["fp_arith vfmadd231pd"] == {"instructions": 2.0, "flops": 16.0}
    assert m["fp_move movsd"] == {"instructions": 0.0, "flops": 0.0}


def test_per_step_cli_writes_json_and_csv(tmp_path):
    p = fc.parse_callgrind(CALLGRIND.splitlines())
    dis = {"/tmp/prog": fc.parse_objdump(OBJDUMP.splitlines())}
    one, two = fc.count(p["costs"], dis), fc.count(p["costs"], dis)
    two["flops"] += 300
    two["flops_by_width"]["f64x4"] += 300
    two["instructions"] += 600
    run = {"case": "c", "particles": 3, "wall_particles": 1, "t_end": 1.0, "threads": 1,
           "neighbour_list_builds": 1}
    one["run"], two["run"] = dict(run, steps=5), dict(run, steps=15)
    for name, d in (("a.json", one), ("b.json", two)):
        (tmp_path / name).write_text(json.dumps(d))
    assert fc.main(["per-step", str(tmp_path / "a.json"), str(tmp_path / "b.json"),
                    "--out", str(tmp_path / "r.json"), "--csv", str(tmp_path / "r.csv")]) == 0
    assert json.loads((tmp_path / "r.json").read_text())["per_fluid_particle_step"]["flops"] == 10.0
    rows = (tmp_path / "r.csv").read_text().splitlines()
    assert rows[0] == "quantity,per_fluid_particle_step,per_fluid_and_wall_particle_step"
    assert rows[1] == "flops,10.0,7.5"
    assert "instructions,20.0,15.0" in rows
