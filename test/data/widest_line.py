"""Exit 1 naming the first line of stdin wider than argv[1] display columns
(combining marks count 0, as a terminal draws them); exit 0 otherwise."""
import sys
import unicodedata

limit = int(sys.argv[1])
for number, line in enumerate(sys.stdin, 1):
    line = line.rstrip("\n")
    width = sum(0 if unicodedata.combining(ch) else 1 for ch in line)
    if width > limit:
        print(f"line {number} is {width} columns, over {limit}: {line}")
        sys.exit(1)
print(f"every line fits {limit} columns")
