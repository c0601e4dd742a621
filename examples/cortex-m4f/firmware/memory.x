/* QEMU's mps2-an386 (Arm MPS2 with the AN386 Cortex-M4 image): 4 MiB of SSRAM1 at 0 for code,
   4 MiB of SSRAM2/3 at 0x20000000 for data. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM : ORIGIN = 0x20000000, LENGTH = 4M
}
