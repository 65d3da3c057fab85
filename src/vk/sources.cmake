# sources of src/vk
