"""CAN payload helpers of the HIL peers, written from the DBC and AUTOSAR rules, not from the
runtime's code (docs/can-codec.md): Intel/Motorola bit placement, physical <-> raw,
and AUTOSAR E2E Profile 05 (CRC-16/CCITT-FALSE over the data after the CRC, then the DataID)."""


def crc16_ccitt_false(data):
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
    return crc


def e2e_p05_protect(payload, counter, data_id):
    """Header at byte 0: CRC low, CRC high, counter; CRC over bytes 2.. then DataID low, high."""
    payload[2] = counter & 0xFF
    crc = crc16_ccitt_false(bytes(payload[2:]) + bytes([data_id & 0xFF, data_id >> 8]))
    payload[0], payload[1] = crc & 0xFF, crc >> 8


def e2e_p05_crc_ok(payload, data_id):
    crc = crc16_ccitt_false(bytes(payload[2:]) + bytes([data_id & 0xFF, data_id >> 8]))
    return payload[0] == crc & 0xFF and payload[1] == crc >> 8


def raw_of(phys, factor, offset, length, signed):
    """round half away from zero, as the DBC rules of the notes say; asserts the raw range."""
    scaled = (phys - offset) / factor
    raw = int(scaled + 0.5) if scaled >= 0 else -int(-scaled + 0.5)
    low, high = (-(1 << (length - 1)), (1 << (length - 1)) - 1) if signed else (0, (1 << length) - 1)
    assert low <= raw <= high, (phys, raw)
    return raw


def put_intel(payload, start, length, raw):
    raw &= (1 << length) - 1
    for i in range(length):  # signal bit i at absolute bit start + i
        if raw >> i & 1:
            payload[(start + i) // 8] |= 1 << ((start + i) % 8)


def get_intel(payload, start, length, signed):
    raw = 0
    for i in range(length):
        bit = start + i
        raw |= (payload[bit // 8] >> (bit % 8) & 1) << i
    if signed and raw >> (length - 1) & 1:
        raw -= 1 << length
    return raw


def put_motorola(payload, start, length, raw):
    raw &= (1 << length) - 1
    bit = start  # the MSB; walk towards the LSB
    for i in range(length - 1, -1, -1):
        if raw >> i & 1:
            payload[bit // 8] |= 1 << (bit % 8)
        bit = bit - 1 if bit % 8 else bit + 15


def self_check():
    """CRC-16/CCITT-FALSE's check value and the DataID 0x1234 reference vector of docs/can-codec.md (counter 1)."""
    assert crc16_ccitt_false(b"123456789") == 0x29B1
    p = bytearray([0, 0, 0, 0x11, 0x22, 0x33, 0x44, 0x55])
    e2e_p05_protect(p, 1, 0x1234)
    assert bytes(p) == bytes.fromhex("F24F011122334455"), p.hex()
    assert e2e_p05_crc_ok(p, 0x1234) and not e2e_p05_crc_ok(p, 0x1235)
    q = bytearray(4)
    put_intel(q, 3, 13, -1234 & 0x1FFF)
    assert get_intel(q, 3, 13, True) == -1234
