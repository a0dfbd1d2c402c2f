#!/usr/bin/python3
"""An independent Modbus TCP server (pymodbus) for interoperability tests of `wirecal-cli sensor read`.

usage: modbus_server.py PORT [VALUE]
Holding registers 0-1: VALUE (default 2345.25; "nan", "inf", "-1000", "3.4e38" too) as IEEE 754
float32, high word first (ABCD).
Input registers 0-1: 987654 as u32, low word first (CDAB).
"""
import struct
import sys

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server import StartTcpServer

port = int(sys.argv[1])
value = struct.pack(">f", float(sys.argv[2]) if len(sys.argv) > 2 else 2345.25)
holding = ModbusSequentialDataBlock(0, list(struct.unpack(">HH", value)) + [0] * 8)
inputs = ModbusSequentialDataBlock(0, [987654 & 0xFFFF, 987654 >> 16] + [0] * 8)
slave = ModbusSlaveContext(hr=holding, ir=inputs, zero_mode=True)
context = ModbusServerContext(slaves={1: slave}, single=False)
print("ready", flush=True)
StartTcpServer(context=context, address=("127.0.0.1", port))
