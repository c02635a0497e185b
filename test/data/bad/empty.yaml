# expect: empty.yaml:1:1: empty scenario
