# expect: task_space_unknown.yaml:2:21: constraint.space: must be joint or task, got 'tool'
constraint: {space: tool}
controllers:
  - {type: pd_gravity}
