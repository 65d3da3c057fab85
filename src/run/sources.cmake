# sources of src/run
