#!/usr/bin/python3
"""Writes the small two-file seeds of the policy fuzz target into policy/ beside this script.

Each seed is an onnx manifest for solo8 naming "policy.onnx", the next-file line of
tests/fuzz/fuzz_support.h, then a network of a few hundred bytes. The shipped test network
(tests/harness/policy/fixtures/solo9_actor.onnx, 155 KB) is mostly weights; these small ones
put the operators, attributes, shapes and storage kinds in front of the fuzzer instead:

  gemm_tanh        obs [1, 8] -> Gemm (transB, raw float) -> Tanh
  normalizer_mlp   obs [batch, 8] -> Sub, Div (Constant and double_data) -> MatMul -> Add
                   -> Elu -> MatMul -> Clip (constant inputs, opset 11)
  shapes           obs [8] -> Unsqueeze -> Reshape -> Flatten -> Concat -> Gemm (int32 and
                   int64 data) -> LeakyRelu -> Sigmoid -> Squeeze (axes attribute, opset 11)
                   -> Mul -> Relu -> Identity

The protobuf wire format is written by hand (field numbers from onnx.proto) so that the script
needs nothing beyond Python. The outputs are committed; run it again after changing it:
  python3 tests/fuzz/corpus/make_policy_seeds.py
"""

import json
import os
import struct

NEXT_FILE = b"\n--solobench-fuzz-next-file--\n"
FLOAT, INT32, INT64, DOUBLE = 1, 6, 7, 11  # TensorProto.DataType
ATTR_FLOAT, ATTR_INT, ATTR_INTS = 1, 2, 7  # AttributeProto.AttributeType
JOINTS = ["FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE", "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"]


def varint(n):
    n &= (1 << 64) - 1  # negative int64 values are ten-byte two's complement
    out = bytearray()
    while True:
        byte = n & 0x7F
        n >>= 7
        if n:
            out.append(byte | 0x80)
        else:
            out.append(byte)
            return bytes(out)


def key(field, wire):
    return varint(field << 3 | wire)


def int_field(field, n):
    return key(field, 0) + varint(n)


def bytes_field(field, data):
    if isinstance(data, str):
        data = data.encode()
    return key(field, 2) + varint(len(data)) + data


def float_field(field, x):
    return key(field, 5) + struct.pack("<f", x)


def tensor(name, dims, values, data_type=FLOAT, raw=True):
    t = b"".join(int_field(1, d) for d in dims) + int_field(2, data_type) + bytes_field(8, name)
    if raw:
        fmt = {FLOAT: "<f", DOUBLE: "<d", INT32: "<i", INT64: "<q"}[data_type]
        return t + bytes_field(9, b"".join(struct.pack(fmt, v) for v in values))
    if data_type == FLOAT:  # packed repeated fields
        return t + bytes_field(4, b"".join(struct.pack("<f", v) for v in values))
    if data_type == DOUBLE:
        return t + bytes_field(10, b"".join(struct.pack("<d", v) for v in values))
    if data_type == INT32:
        return t + bytes_field(5, b"".join(varint(v) for v in values))
    return t + bytes_field(7, b"".join(varint(v) for v in values))


def attribute(name, value, kind):
    a = bytes_field(1, name) + int_field(20, kind)
    if kind == ATTR_FLOAT:
        return a + float_field(2, value)
    if kind == ATTR_INT:
        return a + int_field(3, value)
    return a + b"".join(int_field(8, v) for v in value)


def node(op, inputs, output, attributes=(), tensor_value=None):
    n = b"".join(bytes_field(1, i) for i in inputs) + bytes_field(2, output)
    n += bytes_field(3, output + "_node") + bytes_field(4, op)
    for a in attributes:
        n += bytes_field(5, a)
    if tensor_value is not None:  # a Constant's "value"
        n += bytes_field(5, bytes_field(1, "value") + int_field(20, 4) + bytes_field(5, tensor_value))
    return n


def value_info(name, dims):
    shape = b""
    for d in dims:
        shape += bytes_field(1, bytes_field(2, d) if isinstance(d, str) else int_field(1, d))
    tensor_type = int_field(1, FLOAT) + bytes_field(2, shape)
    return bytes_field(1, name) + bytes_field(2, bytes_field(1, tensor_type))


def model(nodes, initializers, obs_dims, opset=11):
    graph = b"".join(bytes_field(1, n) for n in nodes) + bytes_field(2, "seed")
    graph += b"".join(bytes_field(5, t) for t in initializers)
    graph += bytes_field(11, value_info("obs", obs_dims)) + bytes_field(12, value_info("actions", []))
    opset_import = bytes_field(1, "") + int_field(2, opset)
    return (int_field(1, 7) + bytes_field(2, "solobench-fuzz-seed") + bytes_field(8, opset_import) +
            bytes_field(7, graph))


def manifest():
    return {
        "robot": "solo8", "gait": "trot", "backend": "onnx", "file": "policy.onnx",
        "joint_order": JOINTS,
        "observation": [{"term": "dof_pos", "scale": 1.0}],
        "clip_observations": 100, "action": "position_offset", "action_scale": 0.5,
        "clip_actions": 100, "control_hz": 50,
        "pd": {"kp_Nm_per_rad": 5.0, "kd_Nm_s_per_rad": 0.1},
    }


def ramp(n, scale=0.1):
    return [scale * ((i % 7) - 3) for i in range(n)]


def gemm_tanh():
    return model([node("Gemm", ["obs", "W", "B"], "h", [attribute("transB", 1, ATTR_INT)]),
                  node("Tanh", ["h"], "actions")],
                 [tensor("W", [8, 8], ramp(64)), tensor("B", [8], ramp(8, 0.01))], [1, 8])


def normalizer_mlp():
    mean = tensor("mean_value", [8], ramp(8), raw=False)
    return model([node("Constant", [], "mean", tensor_value=mean),
                  node("Sub", ["obs", "mean"], "centred"),
                  node("Div", ["centred", "std"], "normalized"),
                  node("MatMul", ["normalized", "W1"], "h1"),
                  node("Add", ["h1", "b1"], "h2"),
                  node("Elu", ["h2"], "h3", [attribute("alpha", 1.0, ATTR_FLOAT)]),
                  node("MatMul", ["h3", "W2"], "h4"),
                  node("Clip", ["h4", "lo", "hi"], "actions")],
                 [tensor("std", [8], [1.0 + 0.1 * i for i in range(8)], DOUBLE, raw=False),
                  tensor("W1", [8, 4], ramp(32)), tensor("b1", [4], ramp(4), DOUBLE),
                  tensor("W2", [4, 8], ramp(32), raw=False),
                  tensor("lo", [], [-1.0]), tensor("hi", [], [1.0])], ["batch", 8])


def shapes():
    return model([node("Unsqueeze", ["obs"], "row", [attribute("axes", [0], ATTR_INTS)]),
                  node("Reshape", ["row", "shape"], "row2"),
                  node("Flatten", ["row2"], "flat", [attribute("axis", 1, ATTR_INT)]),
                  node("Concat", ["flat", "flat"], "both", [attribute("axis", 1, ATTR_INT)]),
                  node("Gemm", ["both", "W", "C"], "h",
                       [attribute("alpha", 0.5, ATTR_FLOAT), attribute("beta", 2.0, ATTR_FLOAT)]),
                  node("LeakyRelu", ["h"], "h2", [attribute("alpha", 0.1, ATTR_FLOAT)]),
                  node("Sigmoid", ["h2"], "h3"),
                  node("Squeeze", ["h3"], "h4", [attribute("axes", [0], ATTR_INTS)]),
                  node("Mul", ["h4", "gain"], "h5"),
                  node("Relu", ["h5"], "h6"),
                  node("Identity", ["h6"], "actions")],
                 [tensor("shape", [2], [1, 8], INT64, raw=False),
                  tensor("W", [16, 8], [(i % 5) - 2 for i in range(128)], INT32, raw=False),
                  tensor("C", [1, 8], [(i % 3) - 1 for i in range(8)], INT64),
                  tensor("gain", [1], [2.0], DOUBLE)], [8])


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "policy")
    os.makedirs(out, exist_ok=True)
    for name, network in [("gemm_tanh", gemm_tanh()), ("normalizer_mlp", normalizer_mlp()),
                          ("shapes", shapes())]:
        text = json.dumps(manifest(), indent=1).encode()
        with open(os.path.join(out, "onnx_" + name), "wb") as f:
            f.write(text + NEXT_FILE + network)


if __name__ == "__main__":
    main()
