# nothing here
; or here
* or here
