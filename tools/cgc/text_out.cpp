// The driver's text output (design note in text_out.h).
#include "text_out.h"

namespace cgc_cli {

TextOut& TextOut::operator<<(std::string_view text) {
    if (buffer_) {
        buffer_->append(text);
    } else if (!file_ ||
               (!text.empty() && std::fwrite(text.data(), 1, text.size(), file_) != text.size())) {
        failed_ = true;
    }
    return *this;
}

bool TextOut::flush() {
    if (file_ && std::fflush(file_) != 0) failed_ = true;
    return ok();
}

bool TextOut::close() {
    flush();
    if (closes_ && file_) {
        if (std::fclose(file_) != 0) failed_ = true;
        file_ = nullptr;
    }
    return !failed_;
}

bool TextOut::ok() const {
    return !failed_ && !(file_ && std::ferror(file_));
}

TextOut& standardOutput() {
    static TextOut out(stdout);
    return out;
}

TextOut& standardError() {
    static TextOut err(stderr);
    return err;
}

} // namespace cgc_cli
