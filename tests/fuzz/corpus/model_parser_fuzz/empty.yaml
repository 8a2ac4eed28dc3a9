# expect: 1:1: the model file is empty

