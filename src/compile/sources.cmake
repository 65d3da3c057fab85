# sources of src/compile
